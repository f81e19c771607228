# A generated dovetail (benchmarks/planar_families.py, dovetail-1-4): the lip is 0.6 mm above
# the key, less than the simulator loses between two parts built of convex mesh pieces.
hds: 1
name: dovetail-tight-lip
description: A dovetail key (25.6 mm wide, 14.6 mm high, flanks at 12°) slid along a groove under its
  lip (0.6 mm above the key) into the undercut end stop.
scene:
  fixed:
  - name: groove
    vertices:
    - [-0.1162, -0.0088]
    - [0.0131, -0.0088]
    - [0.0131, 0.0214]
    - [-0.0317, 0.0214]
    - [-0.0317, 0.0152]
    - [-0.00323, 0.0152]
    - [0.0, 0.0]
    - [-0.1162, 0.0]
  moving:
    name: key
    vertices:
    - [-0.0128, 0.0]
    - [0.0128, 0.0]
    - [0.0097, 0.0146]
    - [-0.0097, 0.0146]
  start:
    pose: {x_m: -0.063, y_m: 0.0216}
  goal:
    contacts:
    - [A, '7']
    - [C, '6']
demonstrations:
- name: down-and-slide
  waypoints:
  - {x_m: -0.063, y_m: 0.0216}
  - {x_m: -0.063, y_m: -0.003, speed_m_s: 0.03, force_n: 6}
  - {x_m: -0.0098, y_m: -0.003, speed_m_s: 0.01, force_n: 6}
- name: fast-then-slow
  waypoints:
  - {x_m: -0.063, y_m: 0.0216}
  - {x_m: -0.063, y_m: -0.003, speed_m_s: 0.03, force_n: 6}
  - {x_m: -0.0169, y_m: -0.003, speed_m_s: 0.03, force_n: 6}
  - {x_m: -0.0098, y_m: -0.003, speed_m_s: 0.01, force_n: 6}
- name: tilted-touch
  waypoints:
  - {x_m: -0.063, y_m: 0.0216, theta_deg: 12}
  - {x_m: -0.063, y_m: -0.00034, theta_deg: 12, speed_m_s: 0.03, force_n: 6}
  - {x_m: -0.063, y_m: -0.002, speed_m_s: 0.01, force_n: 6}
  - {x_m: -0.0098, y_m: -0.003, speed_m_s: 0.01, force_n: 6}
