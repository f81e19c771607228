hds: 1
name: j-slot
description: >-
  A square pin guided into a bayonet (J) slot: down a vertical channel, right along a
  horizontal one at its bottom, then up into the hook at its right end. 2 mm clearance per side.
scene:
  fixed:
    - name: plate
      # vertical channel x = -6..6 mm from the top face (y = 0, 3 mm chamfers) down to y = -30 mm;
      # horizontal channel y = -42..-30 mm from x = -6 to 30 mm; hook x = 18..30 mm up to y = -22 mm
      vertices: [[-0.05, -0.07], [0.06, -0.07], [0.06, 0.0], [0.009, 0.0], [0.006, -0.003],
                 [0.006, -0.03], [0.018, -0.03], [0.018, -0.022], [0.03, -0.022], [0.03, -0.042],
                 [-0.006, -0.042], [-0.006, -0.003], [-0.009, 0.0], [-0.05, 0.0]]
  moving:
    name: pin
    vertices: [[-0.004, -0.004], [0.004, -0.004], [0.004, 0.004], [-0.004, 0.004]]
  start:
    pose: {x_m: 0.0, y_m: 0.03}
  goal:
    pose: {x_m: 0.026, y_m: -0.026}   # up in the hook, in its top right corner
# free motion inside the slot is split by where the pin is, so that a hop up into the hook (or a
# drop onto the channel floor) is a transition out of that region only, not out of free space
refine:
  - channel: region
    regions:
      slot_bottom: {x_m: [-0.006, 0.016], y_m: [-0.042, -0.026]}
      hook: {x_m: [0.017, 0.032], y_m: [-0.036, -0.018]}
demonstrations:
  # down along the right wall of the vertical channel, right along the channel floor into the end
  # wall, then up that wall into the hook
  - name: right-wall-floor-up
    waypoints:
      - {x_m: 0.0, y_m: 0.03}                                       # where it starts
      - {x_m: 0.001, y_m: 0.008, speed_m_s: 0.03}                   # above the mouth
      - {x_m: 0.0045, y_m: -0.041, speed_m_s: 0.01, force_n: 6}     # down the right wall (2.5 mm into it) to the floor
      - {x_m: 0.029, y_m: -0.041, speed_m_s: 0.01, force_n: 6}      # along the floor into the end wall
      - {x_m: 0.029, y_m: -0.019, speed_m_s: 0.01, force_n: 6}      # up the end wall into the hook
  # down along the left wall, along the floor, up into the hook
  - name: left-wall-floor-up
    waypoints:
      - {x_m: 0.0, y_m: 0.03}
      - {x_m: -0.001, y_m: 0.008, speed_m_s: 0.03}
      - {x_m: -0.0045, y_m: -0.041, speed_m_s: 0.01, force_n: 3}    # down the left wall into the bottom left corner
      - {x_m: 0.029, y_m: -0.041, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.029, y_m: -0.019, speed_m_s: 0.01, force_n: 3}
  # down the middle onto the floor, up against the horizontal channel's ceiling, slide right
  # along it until the pin rises into the hook, then into its corner
  - name: along-the-ceiling
    waypoints:
      - {x_m: 0.0, y_m: 0.03}
      - {x_m: 0.0, y_m: -0.041, speed_m_s: 0.015, force_n: 3}       # down the middle onto the floor
      - {x_m: 0.004, y_m: -0.031, speed_m_s: 0.01, force_n: 3}      # up against the ceiling (3 mm beyond)
      - {x_m: 0.022, y_m: -0.031, speed_m_s: 0.01, force_n: 3}      # slide right: up into the hook past x = 18 mm
      - {x_m: 0.029, y_m: -0.023, speed_m_s: 0.01, force_n: 3}      # into the hook's top right corner
