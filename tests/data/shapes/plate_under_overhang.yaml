hds: 1
name: plate-under-overhang
description: A thin plate slid along the floor under an overhang to the back wall.
scene:
  fixed:
    - name: base
      vertices: [[-0.15, -0.02], [0.06, -0.02], [0.06, 0.03], [0.01, 0.03], [0.01, 0.006],
                 [0.04, 0.006], [0.04, 0.0], [-0.15, 0.0]]
  moving:
    name: plate
    vertices: [[-0.025, -0.002], [0.025, -0.002], [0.025, 0.002], [-0.025, 0.002]]
  start:
    pose: {x_m: -0.06, y_m: 0.03}
  goal:
    contacts: [[A, '7'], [B, '7'], [B, '6'], [C, '6']]
demonstrations:
  - name: down-and-slide
    waypoints:
      - {x_m: -0.06, y_m: 0.03}
      - {x_m: -0.06, y_m: -0.003, speed_m_s: 0.03, force_n: 4}
      - {x_m: 0.018, y_m: -0.003, speed_m_s: 0.03, force_n: 4}
  - name: tilted-touch
    waypoints:
      - {x_m: -0.06, y_m: 0.03, theta_deg: 8}
      - {x_m: -0.06, y_m: 0.006, theta_deg: 8, speed_m_s: 0.03, force_n: 3}
      - {x_m: -0.06, y_m: -0.002, theta_deg: 0, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.018, y_m: -0.003, speed_m_s: 0.03, force_n: 4}
