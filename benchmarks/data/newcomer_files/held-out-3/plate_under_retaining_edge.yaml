hds: 1
name: plate-under-retaining-edge
description: >-
  A flat plate (battery-style) seated in a tray: one end tucked at an angle under a retaining
  lip on the left wall, then rotated down about that end onto the tray floor. 1.5 mm end
  clearance each side, 3.5 mm under the lip.
scene:
  fixed:
    - name: tray
      # floor y = 0 between x = -0.0315 and 0.0315; lip (underside y = 0.0095) overhangs 8 mm
      # from the left wall; a 4 mm stop on the right
      vertices: [[-0.06, -0.02], [0.06, -0.02], [0.06, 0.004], [0.0315, 0.004], [0.0315, 0.0],
                 [-0.0315, 0.0], [-0.0315, 0.0095], [-0.0235, 0.0095], [-0.0235, 0.016],
                 [-0.06, 0.016]]
  moving:
    name: plate
    # 60 mm x 6 mm; body origin at its bottom-left corner, the end tucked under the lip
    vertices: [[0.0, 0.0], [0.06, 0.0], [0.06, 0.006], [0.0, 0.006]]
  start:
    pose: {x_m: -0.015, y_m: 0.03, theta_deg: 10}
  goal:
    contacts: [[A, '5'], [B, '5']]   # plate flat on the tray floor
demonstrations:
  - name: tuck-to-wall-then-swing
    waypoints:
      - {x_m: -0.015, y_m: 0.03, theta_deg: 10}
      - {x_m: -0.022, y_m: 0.001, theta_deg: 10, speed_m_s: 0.03}                 # left end just right of the lip, above the floor
      - {x_m: -0.0335, y_m: -0.002, theta_deg: 10, speed_m_s: 0.01, force_n: 3}   # under the lip into the wall/floor corner
      - {x_m: -0.0305, y_m: -0.002, theta_deg: 0, speed_m_s: 0.005, force_n: 3}   # swing down onto the floor
  - name: tuck-short-then-swing
    waypoints:
      - {x_m: -0.015, y_m: 0.03, theta_deg: 10}
      - {x_m: -0.022, y_m: 0.001, theta_deg: 10, speed_m_s: 0.03}
      - {x_m: -0.029, y_m: -0.002, theta_deg: 10, speed_m_s: 0.01, force_n: 3}    # on the floor under the lip, clear of the wall
      - {x_m: -0.0300, y_m: -0.002, theta_deg: 0, speed_m_s: 0.005, force_n: 3}
  - name: steep-tuck
    waypoints:
      - {x_m: -0.015, y_m: 0.03, theta_deg: 10}
      - {x_m: -0.021, y_m: 0.001, theta_deg: 14, speed_m_s: 0.03}
      - {x_m: -0.0335, y_m: -0.002, theta_deg: 14, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.0302, y_m: -0.002, theta_deg: 0, speed_m_s: 0.005, force_n: 3}
