hds: 1
name: key-in-keyway
description: >-
  A 20 x 8 mm rectangular key slid along the floor of a 60 mm long, 8.5 mm high keyway to its
  closed end, pressed onto the floor all the way (0.5 mm over the key's top). The keyway's
  floor runs on 30 mm past its mouth, where the key is set down first.
scene:
  fixed:
    - name: housing
      # floor y = 0 from x = -0.09 to the end stop at x = 0; roof y = 0.0085 from x = -0.06
      vertices: [[-0.09, -0.02], [0.02, -0.02], [0.02, 0.03], [-0.06, 0.03], [-0.06, 0.0085],
                 [0.0, 0.0085], [0.0, 0.0], [-0.09, 0.0]]
  moving:
    name: key
    vertices: [[-0.01, -0.004], [0.01, -0.004], [0.01, 0.004], [-0.01, 0.004]]
  start:
    pose: {x_m: -0.075, y_m: 0.04}
  goal:
    pose: {x_m: -0.01, y_m: 0.004}      # against the end stop, on the floor
demonstrations:
  # set down on the floor outside the mouth, then slide in pressed onto the floor to the end
  - name: floor-slide
    waypoints:
      - {x_m: -0.075, y_m: 0.04}
      - {x_m: -0.075, y_m: 0.001, speed_m_s: 0.03, force_n: 4}
      - {x_m: -0.007, y_m: 0.001, speed_m_s: 0.02, force_n: 5}
  # set down too high: the key meets the keyway's mouth face above the floor, is pushed down
  # that face onto the floor and then slides in
  - name: mouth-then-floor
    waypoints:
      - {x_m: -0.075, y_m: 0.04}
      - {x_m: -0.075, y_m: 0.0065, speed_m_s: 0.03}
      - {x_m: -0.067, y_m: 0.0065, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.068, y_m: 0.001, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.007, y_m: 0.001, speed_m_s: 0.02, force_n: 5}
  # set down tilted (one corner first), levelled on the floor, slid in slowly
  - name: tilted-set-down
    waypoints:
      - {x_m: -0.075, y_m: 0.04, theta_deg: 8}
      - {x_m: -0.075, y_m: 0.0055, theta_deg: 8, speed_m_s: 0.03, force_n: 3}
      - {x_m: -0.075, y_m: 0.001, theta_deg: 0, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.007, y_m: 0.001, speed_m_s: 0.01, force_n: 5}
