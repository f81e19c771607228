hds: 1
name: bump-snap
description: >-
  A block pushed over a bump (a 14 degree ramp up to a 5 mm crest, a steep drop behind it) and
  into the pocket between the bump and an end wall, seated on the floor against the wall.
scene:
  fixed:
    - name: base
      # floor at y = 0; the bump's ramp from x = -18 mm up to its 5 mm crest at x = 2 mm, then
      # down to the floor at x = 6 mm; the end wall's face at x = 60 mm, 40 mm high
      vertices: [[-0.15, -0.02], [0.08, -0.02], [0.08, 0.04], [0.06, 0.04], [0.06, 0.0],
                 [0.006, 0.0], [0.002, 0.005], [-0.018, 0.0], [-0.15, 0.0]]
  moving:
    name: block
    vertices: [[-0.02, -0.01], [0.02, -0.01], [0.02, 0.01], [-0.02, 0.01]]
  start:
    pose: {x_m: -0.08, y_m: 0.04}
  goal:
    pose: {x_m: 0.04, y_m: 0.01}    # on the pocket floor, against the end wall
demonstrations:
  # put the block's front corner down half way up the ramp, then one press-and-push: up the
  # ramp, over the crest, down into the pocket and into the wall
  - name: up-the-ramp
    waypoints:
      - {x_m: -0.08, y_m: 0.04}                                   # where it starts
      - {x_m: -0.026, y_m: 0.03, speed_m_s: 0.03}                 # above the ramp
      - {x_m: -0.026, y_m: 0.0105, speed_m_s: 0.01, force_n: 5}   # front corner onto the ramp (2.5 mm into it)
      - {x_m: 0.043, y_m: 0.007, speed_m_s: 0.01, force_n: 8}     # up, over, down, into the wall (3 mm beyond)
  # the same in two steps: up the ramp onto the crest, then over it and on into the wall
  - name: ramp-then-pocket
    waypoints:
      - {x_m: -0.08, y_m: 0.04}
      - {x_m: -0.026, y_m: 0.03, speed_m_s: 0.03}
      - {x_m: -0.026, y_m: 0.0105, speed_m_s: 0.01, force_n: 5}   # onto the ramp
      - {x_m: -0.012, y_m: 0.0125, speed_m_s: 0.008, force_n: 8}  # up the ramp, bottom face onto the crest
      - {x_m: 0.043, y_m: 0.007, speed_m_s: 0.01, force_n: 6}     # off the crest into the pocket, into the wall
  # set the bottom face down on the crest, slide off it into the pocket and on into the wall
  - name: onto-the-crest
    waypoints:
      - {x_m: -0.08, y_m: 0.04}
      - {x_m: -0.01, y_m: 0.03, speed_m_s: 0.03}                  # above the crest
      - {x_m: -0.01, y_m: 0.012, speed_m_s: 0.01, force_n: 5}     # bottom face on the crest, 3 mm into it
      - {x_m: 0.043, y_m: 0.007, speed_m_s: 0.01, force_n: 6}     # off it into the pocket, into the wall
