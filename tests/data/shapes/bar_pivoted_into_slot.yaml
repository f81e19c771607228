hds: 1
name: bar-pivoted-into-slot
description: A bar tilted 20 degrees, its left end put into a shallow slot, pivoted down flat.
scene:
  fixed:
    - name: plate
      vertices: [[-0.1, -0.03], [0.1, -0.03], [0.1, 0.0], [0.031, 0.0], [0.031, -0.008],
                 [-0.031, -0.008], [-0.031, 0.0], [-0.1, 0.0]]
  moving:
    name: bar
    vertices: [[-0.03, -0.004], [0.03, -0.004], [0.03, 0.004], [-0.03, 0.004]]
  start:
    pose: {x_m: 0.0, y_m: 0.04, theta_deg: 20}
  goal:
    contacts: [[A, '5'], [B, '5']]
demonstrations:
  - name: end-in-then-pivot
    waypoints:
      - {x_m: 0.0, y_m: 0.04, theta_deg: 20}
      - {x_m: -0.0022, y_m: 0.0065, theta_deg: 20, speed_m_s: 0.02, force_n: 3}
      - {x_m: 0.001, y_m: -0.0045, theta_deg: 0, speed_m_s: 0.01, force_n: 3}
  - name: lower-then-pivot
    waypoints:
      - {x_m: 0.0, y_m: 0.04, theta_deg: 20}
      - {x_m: -0.003, y_m: 0.012, theta_deg: 20, speed_m_s: 0.03}
      - {x_m: -0.003, y_m: 0.006, theta_deg: 20, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.001, y_m: -0.0045, theta_deg: 0, speed_m_s: 0.01, force_n: 3}
