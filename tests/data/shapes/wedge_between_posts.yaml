hds: 1
name: wedge-between-posts
description: A wedge pushed down between two slanted posts until it is wedged.
scene:
  fixed:
    - name: left
      vertices: [[-0.08, 0.0], [-0.00833, 0.0], [-0.02167, 0.04], [-0.08, 0.04]]
    - name: right
      vertices: [[0.00833, 0.0], [0.08, 0.0], [0.08, 0.04], [0.02167, 0.04]]
  moving:
    name: wedge
    vertices: [[-0.01, 0.0], [0.01, 0.0], [0.02, 0.03], [-0.02, 0.03]]
  start:
    pose: {x_m: 0.0, y_m: 0.06}
  goal:
    contacts: [[A, '2'], [D, '2'], [B, '8'], [C, '8']]   # both flanks on the posts
demonstrations:
  - name: straight-down
    waypoints:
      - {x_m: 0.0, y_m: 0.06}
      - {x_m: 0.0, y_m: 0.003, speed_m_s: 0.02, force_n: 4}
  - name: right-first
    waypoints:
      - {x_m: 0.002, y_m: 0.06}
      - {x_m: 0.002, y_m: 0.008, speed_m_s: 0.02, force_n: 4}
      - {x_m: 0.0, y_m: 0.003, speed_m_s: 0.01, force_n: 4}
