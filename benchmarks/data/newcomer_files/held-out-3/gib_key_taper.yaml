hds: 1
name: gib-key-taper
description: >-
  A tapered gib key (10 mm thick at its heel, 7 mm at its tip, 40 mm long) driven into the
  matching tapered gap between a base and a sloped ceiling (1:13.3 taper) until it locks on
  both faces.
scene:
  fixed:
    - name: housing
      # floor y = 0 from x = -0.1; ceiling slopes from (-0.04, 0.012) down at 0.075 to a back wall at x = 0.045
      vertices: [[-0.1, -0.02], [0.06, -0.02], [0.06, 0.03], [-0.04, 0.03], [-0.04, 0.012],
                 [0.045, 0.005625], [0.045, 0.0], [-0.1, 0.0]]
  moving:
    name: key
    # body origin at the middle of the bottom face; tip on the right
    vertices: [[-0.02, 0.0], [0.02, 0.0], [0.02, 0.007], [-0.02, 0.010]]
  start:
    pose: {x_m: -0.075, y_m: 0.02}
  goal:
    pose: {x_m: 0.0067, y_m: 0.0, theta_deg: 0}   # both faces flush: the taper locks it
demonstrations:
  - name: floor-then-drive
    waypoints:
      - {x_m: -0.075, y_m: 0.02}
      - {x_m: -0.075, y_m: -0.002, speed_m_s: 0.03, force_n: 3}     # down onto the base outside the gap
      - {x_m: 0.012, y_m: -0.002, speed_m_s: 0.02, force_n: 5}      # drive in along the floor until it wedges
  - name: fly-in-then-drive
    waypoints:
      - {x_m: -0.075, y_m: 0.02}
      - {x_m: -0.06, y_m: 0.0015, speed_m_s: 0.03}
      - {x_m: -0.02, y_m: 0.0015, speed_m_s: 0.02}                  # into the gap, 0.5 mm under the ceiling
      - {x_m: 0.02, y_m: -0.002, speed_m_s: 0.01, force_n: 5}       # down and in until it locks
