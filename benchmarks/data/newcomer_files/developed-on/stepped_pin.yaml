hds: 1
name: stepped-pin
description: >-
  A stepped pin (20 x 8 mm head, 8 x 10 mm shank) into a stepped hole (20.6 mm counterbore
  8 mm deep over an 8.5 mm bore 12 mm deep): the shank lands on the counterbore's step off
  centre, slides along the step until it drops into the bore, and the pin is seated with its
  head's underside on the step (0.3 mm clearance per side at the head, 0.25 mm at the shank).
scene:
  fixed:
    - name: plate
      vertices: [[-0.05, -0.04], [0.05, -0.04], [0.05, 0.0], [0.0103, 0.0], [0.0103, -0.008],
                 [0.00425, -0.008], [0.00425, -0.02], [-0.00425, -0.02], [-0.00425, -0.008],
                 [-0.0103, -0.008], [-0.0103, 0.0], [-0.05, 0.0]]
  moving:
    name: pin
    # body origin: middle of the head's underside
    vertices: [[-0.004, -0.01], [0.004, -0.01], [0.004, 0.0], [0.01, 0.0], [0.01, 0.008],
               [-0.01, 0.008], [-0.01, 0.0], [-0.004, 0.0]]
  start:
    pose: {x_m: -0.005, y_m: 0.04}
  goal:
    pose: {x_m: 0.0, y_m: -0.008}     # head's underside on the step, shank in the bore
demonstrations:
  # shank onto the left part of the step, slide right along it pressed down until the shank
  # drops into the bore against its right wall, then down to the seat
  - name: step-left-slide-right
    waypoints:
      - {x_m: -0.005, y_m: 0.04}
      - {x_m: -0.005, y_m: -0.001, speed_m_s: 0.02, force_n: 3}
      - {x_m: 0.0015, y_m: -0.001, speed_m_s: 0.005, force_n: 3}
      - {x_m: 0.001, y_m: -0.011, speed_m_s: 0.005, force_n: 3}
  # the same from the right part of the step, sliding left
  - name: step-right-slide-left
    waypoints:
      - {x_m: -0.005, y_m: 0.04}
      - {x_m: 0.005, y_m: 0.04, speed_m_s: 0.03}
      - {x_m: 0.005, y_m: -0.001, speed_m_s: 0.02, force_n: 3}
      - {x_m: -0.0015, y_m: -0.001, speed_m_s: 0.005, force_n: 3}
      - {x_m: -0.001, y_m: -0.011, speed_m_s: 0.005, force_n: 3}
  # lands tilted on the step (shank corner first), levelled there, then slides right
  - name: tilted-landing
    waypoints:
      - {x_m: -0.005, y_m: 0.04, theta_deg: 6}
      - {x_m: -0.005, y_m: 0.0013, theta_deg: 6, speed_m_s: 0.02, force_n: 3}
      - {x_m: -0.005, y_m: -0.001, theta_deg: 0, speed_m_s: 0.005, force_n: 3}
      - {x_m: 0.0015, y_m: -0.001, speed_m_s: 0.005, force_n: 3}
      - {x_m: 0.001, y_m: -0.011, speed_m_s: 0.005, force_n: 3}
