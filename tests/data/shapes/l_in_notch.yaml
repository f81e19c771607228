hds: 1
name: l-in-notch
description: An L-shaped part slid 100 mm along the floor into a notch at the foot of a wall.
scene:
  fixed:
    - name: base
      vertices: [[-0.2, -0.02], [0.1, -0.02], [0.1, 0.1], [0.06, 0.1], [0.06, 0.01],
                 [0.07, 0.01], [0.07, 0.0], [-0.2, 0.0]]
  moving:
    name: ell
    vertices: [[-0.03, 0.0], [0.03, 0.0], [0.03, 0.008], [-0.02, 0.008], [-0.02, 0.04],
               [-0.03, 0.04]]
  start:
    pose: {x_m: -0.06, y_m: 0.03}
  goal:
    contacts: [[A, '7'], [B, '7'], [B, '6'], [C, '6']]
demonstrations:
  - name: down-and-slide
    waypoints:
      - {x_m: -0.06, y_m: 0.03}
      - {x_m: -0.06, y_m: -0.003, speed_m_s: 0.03, force_n: 4}
      - {x_m: 0.045, y_m: -0.003, speed_m_s: 0.03, force_n: 4}
  - name: tilted-touch
    waypoints:
      - {x_m: -0.06, y_m: 0.03, theta_deg: 10}
      - {x_m: -0.06, y_m: 0.004, theta_deg: 10, speed_m_s: 0.03, force_n: 3}
      - {x_m: -0.06, y_m: -0.002, theta_deg: 0, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.045, y_m: -0.003, speed_m_s: 0.03, force_n: 4}
