hds: 1
name: ramp-to-slot
description: >
  A 30 x 12 mm block pushed along a floor, up a 20 degree ramp onto a 10 mm high
  plateau, and into a 15 mm high slot under a lip that ends at a stop wall.
scene:
  fixed:
    - name: floor            # floor at y = 0 and the stop wall at x = 0.08
      vertices: [[-0.10, -0.02], [0.10, -0.02], [0.10, 0.035], [0.08, 0.035], [0.08, 0.0],
                 [-0.10, 0.0]]
    - name: ramp             # own part, its 20 degree foot sunk 3 mm below the floor face (docs' advice)
      vertices: [[-0.02575, -0.003], [0.08, -0.003], [0.08, 0.01], [0.01, 0.01]]
    - name: lip              # underside at y = 0.025: 3 mm over a block on the plateau
      vertices: [[0.03, 0.025], [0.085, 0.025], [0.085, 0.035], [0.03, 0.035]]
  moving:
    name: block              # body origin at its centre
    vertices: [[-0.015, -0.006], [0.015, -0.006], [0.015, 0.006], [-0.015, 0.006]]
  start:
    pose: {x_m: -0.06, y_m: 0.03, theta_deg: 0}
  goal:
    pose: {x_m: 0.065, y_m: 0.016, theta_deg: 0}   # on the plateau, against the stop, under the lip
demonstrations:
  - name: floor-ramp-slot
    waypoints:
      - {x_m: -0.06, y_m: 0.03}
      - {x_m: -0.06, y_m: 0.0035, speed_m_s: 0.03, force_n: 4}        # onto the floor, 2.5 mm beyond
      - {x_m: -0.045, y_m: 0.0035, speed_m_s: 0.02, force_n: 4}       # slide to just before the ramp foot
      - {x_m: -0.005, y_m: 0.0135, speed_m_s: 0.015, force_n: 6}      # up the ramp: the line 2.5 mm under the corner's path
      - {x_m: 0.07, y_m: 0.0135, speed_m_s: 0.02, force_n: 5}         # along the plateau under the lip into the stop
  - name: set-on-plateau
    waypoints:
      - {x_m: -0.06, y_m: 0.03}
      - {x_m: 0.01, y_m: 0.03, speed_m_s: 0.03}                       # over the ramp top, short of the lip
      - {x_m: 0.01, y_m: 0.0135, speed_m_s: 0.02, force_n: 4}         # down onto the plateau
      - {x_m: 0.07, y_m: 0.0135, speed_m_s: 0.02, force_n: 5}         # slide under the lip into the stop
  - name: tilted-onto-plateau
    waypoints:
      - {x_m: -0.06, y_m: 0.03, theta_deg: 0}
      - {x_m: 0.012, y_m: 0.03, theta_deg: -10, speed_m_s: 0.03}      # right end low
      - {x_m: 0.012, y_m: 0.016, theta_deg: -10, speed_m_s: 0.02, force_n: 3}   # corner onto the plateau
      - {x_m: 0.014, y_m: 0.0135, theta_deg: 0, speed_m_s: 0.01, force_n: 3}    # rotate flat, pressing
      - {x_m: 0.07, y_m: 0.0135, theta_deg: 0, speed_m_s: 0.02, force_n: 5}     # into the slot and the stop
