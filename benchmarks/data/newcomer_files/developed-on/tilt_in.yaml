hds: 1
name: tilt-into-pocket
description: >-
  A 40 x 5 mm bar tilted 10 degrees, one end lowered into a 42 x 6 mm pocket against its end
  wall, then rotated down flat into the pocket (1 mm clearance at each end).
scene:
  fixed:
    - name: plate
      vertices: [[-0.08, -0.03], [0.08, -0.03], [0.08, 0.0], [0.021, 0.0], [0.021, -0.006],
                 [-0.021, -0.006], [-0.021, 0.0], [-0.08, 0.0]]
  moving:
    name: bar
    vertices: [[-0.02, -0.0025], [0.02, -0.0025], [0.02, 0.0025], [-0.02, 0.0025]]
  start:
    pose: {x_m: 0.0, y_m: 0.03, theta_deg: 10}
  goal:
    pose: {x_m: 0.0, y_m: -0.0035, theta_deg: 0}   # flat on the pocket bottom
demonstrations:
  # left end down: onto the pocket bottom, against the left wall, rotate flat, to the middle
  - name: left-end-first
    waypoints:
      - {x_m: 0.0, y_m: 0.03, theta_deg: 10}
      - {x_m: -0.0005, y_m: -0.002, theta_deg: 10, speed_m_s: 0.03, force_n: 3}
      - {x_m: -0.0025, y_m: -0.002, theta_deg: 10, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.0025, y_m: -0.0055, theta_deg: 0, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0, y_m: -0.0055, theta_deg: 0, speed_m_s: 0.005, force_n: 3}
  # the mirror image: turn to -10 degrees first, right end down against the right wall
  - name: right-end-first
    waypoints:
      - {x_m: 0.0, y_m: 0.03, theta_deg: 10}
      - {x_m: 0.0, y_m: 0.03, theta_deg: -10, speed_m_s: 0.02}
      - {x_m: 0.0005, y_m: -0.002, theta_deg: -10, speed_m_s: 0.03, force_n: 3}
      - {x_m: 0.0025, y_m: -0.002, theta_deg: -10, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0025, y_m: -0.0055, theta_deg: 0, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0, y_m: -0.0055, theta_deg: 0, speed_m_s: 0.005, force_n: 3}
