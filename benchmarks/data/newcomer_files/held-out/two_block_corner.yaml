hds: 1
name: two-block-corner
description: >-
  A block with an 8 mm chamfer on its lower right corner seated in the corner formed by a
  floor block and a wall block placed separately, with a 3 mm gap between them at the corner.
scene:
  fixed:
    - name: floor_block          # top face, edge 3, at y = 0
      vertices: [[-0.12, -0.02], [0.03, -0.02], [0.03, 0.0], [-0.12, 0.0]]
    - name: wall_block           # left face, edge 8, at x = 33 mm
      vertices: [[0.033, -0.02], [0.053, -0.02], [0.053, 0.08], [0.033, 0.08]]
  moving:
    name: block
    # A-B the bottom face, B-C the chamfer, C-D the right face
    vertices: [[-0.02, -0.015], [0.012, -0.015], [0.02, -0.007], [0.02, 0.015], [-0.02, 0.015]]
  start:
    pose: {x_m: -0.06, y_m: 0.05}
  goal:
    # bottom face on the floor block, right face on the wall block
    contacts: [[A, '3'], [B, '3'], [C, '8'], [D, '8']]
demonstrations:
  # down onto the floor block, then slide right into the wall block
  - name: floor-then-wall
    waypoints:
      - {x_m: -0.06, y_m: 0.05}                                   # where it starts
      - {x_m: -0.06, y_m: 0.012, speed_m_s: 0.03, force_n: 4}     # 3 mm below the floor: press
      - {x_m: 0.016, y_m: 0.012, speed_m_s: 0.02, force_n: 5}     # slide into the wall (3 mm beyond)
  # over to the wall block first, then down it onto the floor
  - name: wall-then-floor
    waypoints:
      - {x_m: -0.06, y_m: 0.05}
      - {x_m: 0.016, y_m: 0.05, speed_m_s: 0.03, force_n: 4}      # against the wall, 3 mm beyond it
      - {x_m: 0.016, y_m: 0.012, speed_m_s: 0.02, force_n: 5}     # slide down the wall onto the floor
  # diagonally into the corner, pressing into both at once
  - name: diagonal
    waypoints:
      - {x_m: -0.06, y_m: 0.05}
      - {x_m: -0.01, y_m: 0.03, speed_m_s: 0.03}                  # near the corner, still free
      - {x_m: 0.016, y_m: 0.012, speed_m_s: 0.01, force_n: 5}     # into the corner
