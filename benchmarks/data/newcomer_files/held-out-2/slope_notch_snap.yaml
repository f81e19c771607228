hds: 1
name: slope-notch-snap
description: >
  A 30 x 12 mm block with a 4 x 2.5 mm tooth under it is pressed onto a 30 degree slope
  and slid along it until the tooth drops into a 6 mm wide, 3 mm deep notch cut square
  into the slope face.
scene:
  fixed:
    - name: slope
      # slope face through (0, 0) falling to the right at 30 degrees; the notch is centred on (0, 0)
      vertices: [[-0.07, -0.04], [0.0433, -0.04], [0.0433, -0.025],
                 [0.0026, -0.0015], [0.0011, -0.0041],     # down-slope notch wall
                 [-0.0041, -0.0011], [-0.0026, 0.0015],   # notch bottom, up-slope wall
                 [-0.05196, 0.03], [-0.07, 0.03]]          # flat top so the upper corner is not 60 degrees
  moving:
    name: block              # body origin at the middle of its bottom face; tooth below it
    vertices: [[-0.015, 0.0], [-0.002, 0.0], [-0.002, -0.0025], [0.002, -0.0025],
               [0.002, 0.0], [0.015, 0.0], [0.015, 0.012], [-0.015, 0.012]]
  start:
    pose: {x_m: -0.02531, y_m: 0.02616, theta_deg: -30}   # 35 mm up the slope, 10 mm off it, aligned
  goal:
    pose: {x_m: 0.0, y_m: 0.0, theta_deg: -30}            # bottom face on the slope, tooth in the notch
demonstrations:
  - name: slide-down-into-notch
    waypoints:
      - {x_m: -0.02531, y_m: 0.02616, theta_deg: -30}
      - {x_m: -0.03031, y_m: 0.0175, theta_deg: -30, speed_m_s: 0.02, force_n: 4}   # tooth onto the slope (2.5 mm beyond)
      - {x_m: 0.00221, y_m: -0.00417, theta_deg: -30, speed_m_s: 0.015, force_n: 5} # slide down, 2.5 mm into the face and 4 mm past the notch
  - name: push-up-into-notch
    waypoints:
      - {x_m: -0.02531, y_m: 0.02616, theta_deg: -30}
      - {x_m: 0.03098, y_m: -0.00634, theta_deg: -30, speed_m_s: 0.03}              # parallel to the slope, to 30 mm below the notch
      - {x_m: 0.02598, y_m: -0.015, theta_deg: -30, speed_m_s: 0.02, force_n: 4}    # tooth onto the slope
      - {x_m: -0.00471, y_m: -0.00017, theta_deg: -30, speed_m_s: 0.015, force_n: 5} # slide up, 4 mm past the notch
  - name: tilted-touchdown
    waypoints:
      - {x_m: -0.02531, y_m: 0.02616, theta_deg: -30}
      - {x_m: -0.02098, y_m: 0.02366, theta_deg: -40, speed_m_s: 0.02}              # tilted 10 degrees steeper than the slope
      - {x_m: -0.02598, y_m: 0.015, theta_deg: -40, speed_m_s: 0.02, force_n: 3}    # lower end and tooth onto the slope
      - {x_m: -0.01732, y_m: 0.01, theta_deg: -30, speed_m_s: 0.01, force_n: 3}     # flatten onto the slope while sliding down
      - {x_m: 0.00221, y_m: -0.00417, theta_deg: -30, speed_m_s: 0.015, force_n: 5} # on down into the notch
