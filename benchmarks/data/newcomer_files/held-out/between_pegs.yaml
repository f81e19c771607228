hds: 1
name: between-pegs
description: >-
  A rectangular block lowered between two octagonal pegs (placed separately) onto a base
  plate; 2.6 mm clearance per side between the pegs' flats, their slanted tops guiding it.
scene:
  fixed:
    - name: base
      vertices: [[-0.08, -0.02], [0.08, -0.02], [0.08, 0.0], [-0.08, 0.0]]
    - name: left_peg
      vertices: [[-0.0196, 0.0115], [-0.0239, 0.0158], [-0.0301, 0.0158], [-0.0344, 0.0115],
                 [-0.0344, 0.0053], [-0.0301, 0.001], [-0.0239, 0.001], [-0.0196, 0.0053]]
    - name: right_peg
      vertices: [[0.0344, 0.0115], [0.0301, 0.0158], [0.0239, 0.0158], [0.0196, 0.0115],
                 [0.0196, 0.0053], [0.0239, 0.001], [0.0301, 0.001], [0.0344, 0.0053]]
  moving:
    name: block
    vertices: [[-0.017, -0.008], [0.017, -0.008], [0.017, 0.008], [-0.017, 0.008]]
  start:
    pose: {x_m: -0.004, y_m: 0.05}
  goal:
    contacts: [[A, '3'], [B, '3']]   # the block's bottom face flat on the base's top
# free motion above the gap between the pegs is its own state, so that "lowered freely onto the
# base" is a transition from there only
refine:
  - {channel: region, regions: {above_gap: {x_m: [-0.006, 0.006], y_m: [0.006, 0.035]}}}
demonstrations:
  # onto the left peg's slanted top, slide down it and its flank (pressed 1 mm into it) onto the base
  - name: left-peg-guided
    waypoints:
      - {x_m: -0.004, y_m: 0.05}                                   # where it starts
      - {x_m: -0.004, y_m: 0.03, speed_m_s: 0.03}                  # above the gap
      - {x_m: -0.004, y_m: 0.019, speed_m_s: 0.01, force_n: 3}     # left corner onto the peg's slant
      - {x_m: -0.0036, y_m: 0.005, speed_m_s: 0.01, force_n: 3}    # down the slant and flank, onto the base (3 mm below)
  # the same along the right peg
  - name: right-peg-guided
    waypoints:
      - {x_m: -0.004, y_m: 0.05}
      - {x_m: 0.004, y_m: 0.03, speed_m_s: 0.03}
      - {x_m: 0.004, y_m: 0.019, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0036, y_m: 0.005, speed_m_s: 0.01, force_n: 3}
  # straight down the middle onto the base
  - name: straight-down
    waypoints:
      - {x_m: -0.004, y_m: 0.05}
      - {x_m: 0.0, y_m: 0.03, speed_m_s: 0.03}
      - {x_m: 0.0, y_m: 0.005, speed_m_s: 0.01, force_n: 3}      # onto the base, 3 mm below: press
