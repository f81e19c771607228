hds: 1
name: hexagon-in-v
description: A hexagon seated against two inclined stops.
scene:
  fixed:
    - name: left
      vertices: [[-0.04, -0.02], [-0.004, -0.02], [-0.004, 0.00731], [-0.04, 0.0281]]
    - name: right
      vertices: [[0.004, -0.02], [0.04, -0.02], [0.04, 0.0281], [0.004, 0.00731]]
  moving:
    name: hexagon
    vertices: [[0.0, 0.015], [-0.01299, 0.0075], [-0.01299, -0.0075], [0.0, -0.015],
               [0.01299, -0.0075], [0.01299, 0.0075]]
  start:
    pose: {x_m: 0.0, y_m: 0.06}
  goal:
    contacts: [[C, '3'], [c, s3], [E, '7'], [h, s4]]
demonstrations:
  - name: straight-down
    waypoints:
      - {x_m: 0.0, y_m: 0.06}
      - {x_m: 0.0, y_m: 0.017, speed_m_s: 0.02, force_n: 4}
  - name: right-first
    waypoints:
      - {x_m: 0.003, y_m: 0.06}
      - {x_m: 0.003, y_m: 0.02, speed_m_s: 0.02, force_n: 4}
      - {x_m: 0.0, y_m: 0.017, speed_m_s: 0.01, force_n: 4}
