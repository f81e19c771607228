hds: 1
name: block-in-corner
description: A square block pushed into the corner of an L-shaped fixture.
scene:
  fixed:
    - name: corner
      vertices: [[-0.15, -0.02], [0.06, -0.02], [0.06, 0.1], [0.04, 0.1], [0.04, 0.0], [-0.15, 0.0]]
  moving:
    name: block
    vertices: [[-0.02, -0.015], [0.02, -0.015], [0.02, 0.015], [-0.02, 0.015]]
  start:
    pose: {x_m: -0.06, y_m: 0.05, theta_deg: 0}
  goal:
    pose: {x_m: 0.02, y_m: 0.015, theta_deg: 0}
demonstrations:
  - name: down-then-slide
    waypoints:
      - {x_m: -0.06, y_m: 0.05}
      - {x_m: -0.06, y_m: 0.012, speed_m_s: 0.03, force_n: 4}
      - {x_m: 0.025, y_m: 0.012, speed_m_s: 0.02, force_n: 4}
  - name: wall-first
    waypoints:
      - {x_m: -0.06, y_m: 0.05}
      - {x_m: 0.025, y_m: 0.05, speed_m_s: 0.03, force_n: 4}
      - {x_m: 0.025, y_m: 0.012, speed_m_s: 0.02, force_n: 4}
  - name: tilted-touch
    waypoints:
      - {x_m: -0.06, y_m: 0.05, theta_deg: 15}
      - {x_m: -0.06, y_m: 0.017, theta_deg: 15, speed_m_s: 0.03, force_n: 3}
      - {x_m: -0.06, y_m: 0.013, theta_deg: 0, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.025, y_m: 0.012, speed_m_s: 0.02, force_n: 4}
