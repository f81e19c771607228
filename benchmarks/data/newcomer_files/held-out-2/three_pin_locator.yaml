hds: 1
name: three-pin-locator
description: >
  A 40 x 25 mm plate located 3-2-1 style in the plane against three 8 mm locating pins:
  two under its bottom edge, one beside its left edge.
scene:
  fixed:
    # pins as octagons, 4 mm from centre to each flat, flats square to x and y
    - name: pin_left_bottom      # top flat at y = 0
      vertices: [[-0.008, -0.002343], [-0.010343, 0.0], [-0.013657, 0.0], [-0.016, -0.002343],
                 [-0.016, -0.005657], [-0.013657, -0.008], [-0.010343, -0.008], [-0.008, -0.005657]]
    - name: pin_right_bottom     # top flat at y = 0
      vertices: [[0.016, -0.002343], [0.013657, 0.0], [0.010343, 0.0], [0.008, -0.002343],
                 [0.008, -0.005657], [0.010343, -0.008], [0.013657, -0.008], [0.016, -0.005657]]
    - name: pin_side             # right flat at x = -0.020
      vertices: [[-0.020, 0.014157], [-0.022343, 0.0165], [-0.025657, 0.0165], [-0.028, 0.014157],
                 [-0.028, 0.010843], [-0.025657, 0.0085], [-0.022343, 0.0085], [-0.020, 0.010843]]
  moving:
    name: plate                  # body origin at its centre
    vertices: [[-0.02, -0.0125], [0.02, -0.0125], [0.02, 0.0125], [-0.02, 0.0125]]
  start:
    pose: {x_m: 0.03, y_m: 0.05, theta_deg: 0}
  goal:
    pose: {x_m: 0.0, y_m: 0.0125, theta_deg: 0}   # bottom on both lower pins, left edge on the side pin
demonstrations:
  - name: down-then-left
    waypoints:
      - {x_m: 0.03, y_m: 0.05}
      - {x_m: 0.006, y_m: 0.03, speed_m_s: 0.03}                      # over the two lower pins
      - {x_m: 0.006, y_m: 0.010, speed_m_s: 0.02, force_n: 4}          # down onto them, 2.5 mm beyond
      - {x_m: -0.003, y_m: 0.010, speed_m_s: 0.015, force_n: 4}        # slide left into the side pin, 3 mm beyond
  - name: left-then-down
    waypoints:
      - {x_m: 0.03, y_m: 0.05}
      - {x_m: 0.01, y_m: 0.018, speed_m_s: 0.03}                       # level with the side pin, above the lower ones
      - {x_m: -0.003, y_m: 0.018, speed_m_s: 0.02, force_n: 4}         # against the side pin
      - {x_m: -0.003, y_m: 0.010, speed_m_s: 0.015, force_n: 4}        # slide down it onto the lower pins
  - name: tilted-touchdown
    waypoints:
      - {x_m: 0.03, y_m: 0.05, theta_deg: 0}
      - {x_m: 0.004, y_m: 0.03, theta_deg: -10, speed_m_s: 0.03}       # tilted, right end low
      - {x_m: 0.004, y_m: 0.014, theta_deg: -10, speed_m_s: 0.02, force_n: 3}   # touch down on the right pin
      - {x_m: 0.002, y_m: 0.010, theta_deg: 0, speed_m_s: 0.01, force_n: 4}     # rotate flat onto both pins
      - {x_m: -0.003, y_m: 0.010, theta_deg: 0, speed_m_s: 0.015, force_n: 4}   # slide left into the side pin
