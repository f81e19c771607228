hds: 1
name: under-overhang
description: >-
  A 30 x 5 mm flat plate slid along a floor plate under a bracket's shelf (5.8 mm above the
  floor: 0.8 mm clearance over the plate) and seated against the bracket's back wall under
  the shelf. The floor plate stops 2 mm short of the bracket.
scene:
  fixed:
    - name: floor              # a-d, edges 1-4; edge 3 (c -> d) its top at y = 0, c its end
      vertices: [[-0.08, -0.01], [0.023, -0.01], [0.023, 0.0], [-0.08, 0.0]]
    - name: bracket            # e-j, edges 5-10; 9 (i -> j) the shelf's underside, 10 (j -> e)
                               # the back wall under it, i the shelf's front lower corner
      vertices: [[0.025, -0.01], [0.04, -0.01], [0.04, 0.02], [-0.01, 0.02], [-0.01, 0.0058],
                 [0.025, 0.0058]]
  moving:
    name: plate
    # A bottom-left, B bottom-right, C top-right, D top-left; s1 bottom, s2 front (right) end
    vertices: [[-0.015, -0.0025], [0.015, -0.0025], [0.015, 0.0025], [-0.015, 0.0025]]
  start:
    pose: {x_m: -0.06, y_m: 0.03, theta_deg: 0}
  goal:
    contacts: [[A, '3'], [B, '10']]   # flat on the floor, its front end on the back wall
demonstrations:
  # down onto the floor well before the shelf, then slide in pressed 2.5 mm into the floor,
  # to 2.5 mm beyond the back wall
  - name: land-and-slide
    waypoints:
      - {x_m: -0.06, y_m: 0.03}
      - {x_m: -0.045, y_m: 0.01, speed_m_s: 0.03}
      - {x_m: -0.045, y_m: 0.0, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0125, y_m: 0.0, speed_m_s: 0.01, force_n: 3}
  # land tilted 6 deg (the back end first), lay it flat while pressing, then slide in, slowing
  # down under the shelf
  - name: tilted-landing
    waypoints:
      - {x_m: -0.06, y_m: 0.03, theta_deg: 6}
      - {x_m: -0.045, y_m: 0.01, theta_deg: 6, speed_m_s: 0.03}
      - {x_m: -0.045, y_m: 0.002, theta_deg: 6, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.043, y_m: 0.0, theta_deg: 0, speed_m_s: 0.004, force_n: 3}
      - {x_m: -0.015, y_m: 0.0, speed_m_s: 0.015, force_n: 3}
      - {x_m: 0.0125, y_m: 0.0, speed_m_s: 0.006, force_n: 3}
  # slid in just over the floor (0.3 mm) into the back wall, then pressed down and into the
  # wall at once
  - name: wall-then-down
    waypoints:
      - {x_m: -0.06, y_m: 0.03}
      - {x_m: -0.03, y_m: 0.0028, speed_m_s: 0.03}
      - {x_m: 0.0125, y_m: 0.0028, speed_m_s: 0.008, force_n: 3}
      - {x_m: 0.0125, y_m: 0.0, speed_m_s: 0.004, force_n: 3}
