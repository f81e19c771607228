hds: 1
name: hook-over-ledge
description: >-
  An L-shaped hook (44 x 6 mm arm, 4 x 8 mm lip hanging from its left end) hooked over a
  6 mm thick ledge that sticks out 30 mm to the left of its post: moved above the ledge,
  lowered past its free edge until the arm rests on the ledge's top, then pulled back (to the
  right) until the lip's inner face catches the ledge's edge.
scene:
  fixed:
    - name: bracket
      # post x = 0 … 0.012 below the ledge; ledge top y = 0, bottom y = -0.006, free edge x = -0.03
      vertices: [[0.0, -0.06], [0.012, -0.06], [0.012, 0.0], [-0.03, 0.0], [-0.03, -0.006],
                 [0.0, -0.006]]
  moving:
    name: hook
    # body origin: the inner corner of the L (lip's inner face meets the arm's underside)
    vertices: [[-0.004, -0.008], [0.0, -0.008], [0.0, 0.0], [0.04, 0.0], [0.04, 0.006],
               [-0.004, 0.006]]
  start:
    pose: {x_m: 0.0, y_m: 0.03}
  goal:
    pose: {x_m: -0.03, y_m: 0.0}      # arm on the ledge's top, lip against its edge
demonstrations:
  # over, past the edge; down until the arm rests on the top (pressed); pull back pressed
  # down until the lip catches the edge
  - name: over-down-pull
    waypoints:
      - {x_m: 0.0, y_m: 0.03}
      - {x_m: -0.0325, y_m: 0.03, speed_m_s: 0.04}
      - {x_m: -0.0325, y_m: -0.003, speed_m_s: 0.02, force_n: 3}
      - {x_m: -0.027, y_m: -0.003, speed_m_s: 0.005, force_n: 3}
  # lowered too early: the lip lands on the ledge's top, is slid left just off its edge,
  # then pulled back and down along the edge face (lip pressed on it) until the arm rests on the top
  - name: lip-on-top-first
    waypoints:
      - {x_m: 0.0, y_m: 0.03}
      - {x_m: -0.024, y_m: 0.03, speed_m_s: 0.04}
      - {x_m: -0.024, y_m: 0.0075, speed_m_s: 0.02, force_n: 3}
      - {x_m: -0.0303, y_m: 0.0075, speed_m_s: 0.005, force_n: 3}
      - {x_m: -0.0285, y_m: -0.003, speed_m_s: 0.005, force_n: 3}
  # tilted lip-down over the edge, levelled onto the top, then pulled back
  - name: tilted-hooking
    waypoints:
      - {x_m: 0.0, y_m: 0.03}
      - {x_m: -0.033, y_m: 0.03, theta_deg: 10, speed_m_s: 0.04}
      - {x_m: -0.033, y_m: 0.003, theta_deg: 10, speed_m_s: 0.02}
      - {x_m: -0.033, y_m: -0.003, theta_deg: 0, speed_m_s: 0.005, force_n: 3}
      - {x_m: -0.027, y_m: -0.003, speed_m_s: 0.005, force_n: 3}
