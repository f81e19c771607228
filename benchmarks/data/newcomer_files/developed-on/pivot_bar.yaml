hds: 1
name: pivot-bar
description: >-
  A 60 x 8 mm bar pivoted into a 61 mm long, 10 mm deep slot (0.5 mm clearance at each end):
  its left end is put into the slot's bottom-left corner tilted, then the bar is turned down
  about that corner while pushed into it. Turned about a point away from the left wall its
  right end would jam on the slot's right wall, so the left end must stay in the corner.
scene:
  fixed:
    - name: plate
      # a-h, edges 1-8: edge 4 the slot's right wall, 5 its bottom, 6 its left wall; f the
      # slot's bottom-left corner, g the rim corner above it
      vertices: [[-0.08, -0.03], [0.08, -0.03], [0.08, 0.0], [0.0305, 0.0], [0.0305, -0.010],
                 [-0.0305, -0.010], [-0.0305, 0.0], [-0.08, 0.0]]
  moving:
    name: bar
    # body origin at the bar's bottom-left corner A, so turning the stage pivots about it;
    # s1 bottom face, s2 right end, s3 top, s4 left end
    vertices: [[0.0, 0.0], [0.060, 0.0], [0.060, 0.008], [0.0, 0.008]]
  start:
    pose: {x_m: -0.05, y_m: 0.04, theta_deg: 0}
  goal:
    contacts: [[A, '5'], [B, '5']]   # the bar's bottom face flat on the slot's bottom
demonstrations:
  # tilt 20 deg, lower the left end into the slot close to the left wall, push it into the
  # corner (left end's top corner D on the wall), then turn down in steps: A held 2 mm below
  # the bottom and 1.5 mm left of where D touches the wall
  - name: corner-then-pivot
    waypoints:
      - {x_m: -0.05, y_m: 0.04}
      - {x_m: -0.0270, y_m: 0.006, theta_deg: 20, speed_m_s: 0.03}
      - {x_m: -0.0270, y_m: -0.012, theta_deg: 20, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.02926, y_m: -0.012, theta_deg: 20, speed_m_s: 0.005, force_n: 3}
      - {x_m: -0.02993, y_m: -0.012, theta_deg: 15, speed_m_s: 0.003, force_n: 3}
      - {x_m: -0.03061, y_m: -0.012, theta_deg: 10, speed_m_s: 0.003, force_n: 3}
      - {x_m: -0.03130, y_m: -0.012, theta_deg: 5, speed_m_s: 0.003, force_n: 3}
      - {x_m: -0.0320, y_m: -0.012, theta_deg: 0, speed_m_s: 0.003, force_n: 3}
  # land the tilted end on the slot bottom 5 mm from the wall, slide it left into the corner
  # along the bottom, then turn down
  - name: land-slide-pivot
    waypoints:
      - {x_m: -0.05, y_m: 0.04}
      - {x_m: -0.0230, y_m: 0.006, theta_deg: 20, speed_m_s: 0.03}
      - {x_m: -0.0230, y_m: -0.012, theta_deg: 20, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.02926, y_m: -0.012, theta_deg: 20, speed_m_s: 0.005, force_n: 3}
      - {x_m: -0.03061, y_m: -0.012, theta_deg: 10, speed_m_s: 0.003, force_n: 3}
      - {x_m: -0.0320, y_m: -0.012, theta_deg: 0, speed_m_s: 0.003, force_n: 3}
  # a steeper entry (30 deg), then the same turn down
  - name: steep-pivot
    waypoints:
      - {x_m: -0.05, y_m: 0.04}
      - {x_m: -0.0255, y_m: 0.008, theta_deg: 30, speed_m_s: 0.03}
      - {x_m: -0.0255, y_m: -0.012, theta_deg: 30, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.0280, y_m: -0.012, theta_deg: 30, speed_m_s: 0.005, force_n: 3}
      - {x_m: -0.02926, y_m: -0.012, theta_deg: 20, speed_m_s: 0.003, force_n: 3}
      - {x_m: -0.03061, y_m: -0.012, theta_deg: 10, speed_m_s: 0.003, force_n: 3}
      - {x_m: -0.0320, y_m: -0.012, theta_deg: 0, speed_m_s: 0.003, force_n: 3}
