hds: 1
name: l-part-in-l-recess
description: >-
  An L-shaped part (a 10 mm leg with a 24 mm flange to one side) seated into an L-shaped recess:
  a 12 mm slot 30 mm deep for the leg and a one-sided counterbore 8 mm deep for the flange.
scene:
  fixed:
    - name: plate
      vertices: [[-0.08, -0.06], [0.08, -0.06], [0.08, 0.0], [0.032, 0.0], [0.032, -0.008],
                 [0.006, -0.008], [0.006, -0.03], [-0.006, -0.03], [-0.006, 0.0], [-0.08, 0.0]]
  moving:
    name: l-part
    vertices: [[-0.005, -0.03], [0.005, -0.03], [0.005, -0.007], [0.029, -0.007],
               [0.029, 0.0], [-0.005, 0.0]]
  start:
    pose: {x_m: 0.0, y_m: 0.04}
  goal:
    contacts: [[A, '7'], [B, '7']]   # the leg's end flat on the slot's bottom
demonstrations:
  # leg into the slot, onto its right wall, down the wall to the bottom, then to the middle
  - name: right-wall
    waypoints:
      - {x_m: 0.0, y_m: 0.04}
      - {x_m: 0.0, y_m: 0.015, speed_m_s: 0.03}
      - {x_m: 0.0025, y_m: 0.015, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0025, y_m: -0.003, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.005, force_n: 3}
  - name: left-wall
    waypoints:
      - {x_m: 0.0, y_m: 0.04}
      - {x_m: 0.0, y_m: 0.015, speed_m_s: 0.03}
      - {x_m: -0.0025, y_m: 0.015, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.0025, y_m: -0.003, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.005, force_n: 3}
