hds: 1
name: angled-pin-bore
description: >
  A 10 mm pin inserted into a 12 mm bore drilled 30 degrees from the vertical, 22 mm
  deep along its axis, in a block whose top face is y = 0. The acute edge of the bore's
  mouth carries a 3 mm chamfer.
scene:
  fixed:
    - name: block
      # bore axis from the mouth centre (0, 0) along (0.5, -0.866); walls 6 mm either side
      vertices: [[-0.05, -0.04], [0.06, -0.04], [0.06, 0.0],
                 [0.00993, 0.0], [0.00843, -0.0026],        # chamfer on the acute (60 degree) edge
                 [0.0162, -0.01605], [0.0058, -0.02205],    # bore bottom corners
                 [-0.00693, 0.0], [-0.05, 0.0]]
  moving:
    name: pin                # 10 x 30 mm, body origin at its centre, tip at body y = -15 mm
    vertices: [[-0.005, -0.015], [0.005, -0.015], [0.005, 0.015], [-0.005, 0.015]]
  start:
    pose: {x_m: -0.02, y_m: 0.04, theta_deg: 0}       # upright, above and left of the mouth
  goal:
    pose: {x_m: 0.0035, y_m: -0.00606, theta_deg: 30}  # tip on the bore bottom, pin along the axis
demonstrations:
  - name: align-then-axial
    waypoints:
      - {x_m: -0.02, y_m: 0.04, theta_deg: 0}
      - {x_m: -0.0125, y_m: 0.02165, theta_deg: 30, speed_m_s: 0.03}               # on the bore axis, tip 10 mm above the mouth
      - {x_m: 0.00475, y_m: -0.00823, theta_deg: 30, speed_m_s: 0.01, force_n: 5}   # along the axis, 2.5 mm past the seat
  - name: in-then-down-the-wall
    waypoints:
      - {x_m: -0.02, y_m: 0.04, theta_deg: 0}
      - {x_m: -0.0125, y_m: 0.02165, theta_deg: 30, speed_m_s: 0.03}
      - {x_m: 0.0, y_m: 0.0, theta_deg: 30, speed_m_s: 0.02}                       # half way in on the axis
      - {x_m: 0.00258, y_m: -0.00948, theta_deg: 30, speed_m_s: 0.01, force_n: 4}   # pressed 1.5 mm into the lower (left) wall, down to the bottom
  - name: tilted-entry
    waypoints:
      - {x_m: -0.02, y_m: 0.04, theta_deg: 0}
      - {x_m: -0.00913, y_m: 0.02103, theta_deg: 20, speed_m_s: 0.03}              # only 20 degrees of tilt, tip 8 mm above the mouth on the axis
      - {x_m: -0.00113, y_m: 0.00717, theta_deg: 20, speed_m_s: 0.01, force_n: 4}   # tip 8 mm in; the shank meets the chamfered edge
      - {x_m: 0.00475, y_m: -0.00823, theta_deg: 30, speed_m_s: 0.008, force_n: 5}  # turn onto the axis while pushing to the bottom
