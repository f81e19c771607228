hds: 1
name: trapezoid-tapered-pocket
description: >-
  A trapezoidal part (narrow end first) lowered into a matching tapered pocket in a plate;
  1.5 mm clearance per side at the bottom, the tapered walls centre it.
scene:
  fixed:
    - name: plate
      # pocket 28 mm wide at the bottom (y = -0.02), 44 mm at the mouth (y = 0), walls 21.8° off vertical
      vertices: [[-0.1, -0.05], [0.1, -0.05], [0.1, 0.0], [0.022, 0.0], [0.014, -0.02],
                 [-0.014, -0.02], [-0.022, 0.0], [-0.1, 0.0]]
  moving:
    name: trapezoid
    # 25 mm at the bottom, 39.4 mm at the top, 18 mm tall; body origin at its centre
    vertices: [[-0.0125, -0.009], [0.0125, -0.009], [0.0197, 0.009], [-0.0197, 0.009]]
  start:
    pose: {x_m: 0.004, y_m: 0.04, theta_deg: 0}
  goal:
    contacts: [[A, '5'], [B, '5']]   # bottom face flat on the pocket floor
demonstrations:
  - name: straight-down
    waypoints:
      - {x_m: 0.004, y_m: 0.04}
      - {x_m: 0.004, y_m: 0.0, speed_m_s: 0.03}
      - {x_m: 0.0, y_m: -0.014, speed_m_s: 0.01, force_n: 4}      # 3 mm below the seat: press
  - name: taper-guided
    waypoints:
      - {x_m: 0.004, y_m: 0.04}
      - {x_m: 0.008, y_m: 0.012, speed_m_s: 0.03}
      - {x_m: 0.008, y_m: -0.014, speed_m_s: 0.01, force_n: 4}    # right corner lands on the taper, slides down it
      - {x_m: -0.001, y_m: -0.013, speed_m_s: 0.005, force_n: 4}  # along the floor to the middle
  - name: tilted-entry
    waypoints:
      - {x_m: 0.004, y_m: 0.04, theta_deg: 5}
      - {x_m: 0.0, y_m: 0.004, theta_deg: 5, speed_m_s: 0.03}
      - {x_m: 0.0, y_m: -0.014, theta_deg: 0, speed_m_s: 0.008, force_n: 4}
