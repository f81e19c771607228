hds: 1
name: bent-channel
description: >-
  A short rectangular slider pushed down a 12 mm channel that bends 30 degrees to the right half
  way down: it must turn 30 degrees at the bend to reach the channel's end face.
scene:
  fixed:
    - name: block
      # vertical channel x = -6..6 mm from the top face (3 mm chamfers) down to the bend at
      # y = -30 mm (centreline), then 30 mm along (0.5, -0.866) to the end face
      vertices: [[-0.05, -0.08], [0.06, -0.08], [0.06, 0.0], [0.009, 0.0], [0.006, -0.003],
                 [0.006, -0.0284], [0.0202, -0.053], [0.0098, -0.059], [-0.006, -0.0316],
                 [-0.006, -0.003], [-0.009, 0.0], [-0.05, 0.0]]
  moving:
    name: slider
    vertices: [[-0.004, -0.007], [0.004, -0.007], [0.004, 0.007], [-0.004, 0.007]]
  start:
    pose: {x_m: 0.0, y_m: 0.03}
  goal:
    pose: {x_m: 0.0115, y_m: -0.0499, theta_deg: 30}   # turned, its end face on the channel's end
# free motion inside the channel's lower part (both sides of the bend) is its own state, so the
# free run down the bent leg to the end face is a transition out of that region only
refine:
  - {channel: region, regions: {bend: {x_m: [-0.006, 0.018], y_m: [-0.054, -0.024]}}}
demonstrations:
  # down the left (outer) wall, turning at the bend while sliding on, then on to the end face
  - name: outer-wall
    waypoints:
      - {x_m: 0.0, y_m: 0.03}                                                   # where it starts
      - {x_m: -0.001, y_m: 0.01, speed_m_s: 0.03}                               # above the mouth
      - {x_m: -0.0035, y_m: -0.022, speed_m_s: 0.01, force_n: 3}                # down the left wall (1.5 mm into it)
      - {x_m: 0.0035, y_m: -0.037, theta_deg: 30, speed_m_s: 0.006, force_n: 3} # into the bend, turning
      - {x_m: 0.013, y_m: -0.0525, theta_deg: 30, speed_m_s: 0.008, force_n: 3} # along the bent leg into its end (3 mm beyond)
  # down the right (inner) wall to the bend's corner, turn about it, on to the end face
  - name: inner-wall
    waypoints:
      - {x_m: 0.0, y_m: 0.03}
      - {x_m: 0.001, y_m: 0.01, speed_m_s: 0.03}
      - {x_m: 0.0035, y_m: -0.02, speed_m_s: 0.01, force_n: 3}                  # down the right wall
      - {x_m: 0.0035, y_m: -0.03, theta_deg: 15, speed_m_s: 0.006, force_n: 3}  # past its corner, starting to turn
      - {x_m: 0.009, y_m: -0.042, theta_deg: 30, speed_m_s: 0.006, force_n: 3}  # turned, in the bent leg
      - {x_m: 0.013, y_m: -0.0525, theta_deg: 30, speed_m_s: 0.008, force_n: 3} # into the end face
