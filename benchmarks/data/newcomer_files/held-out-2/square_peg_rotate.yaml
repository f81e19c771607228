hds: 1
name: square-peg-rotate
description: >
  A 20 mm square peg arrives turned 45 degrees and must be squared up to enter a
  22 mm square (unchamfered) hole 20 mm deep in a plate, then pushed to the bottom.
scene:
  fixed:
    - name: plate            # a plate with a square hole open at the top (y = 0)
      vertices: [[-0.06, -0.03], [0.06, -0.03], [0.06, 0.0], [0.011, 0.0], [0.011, -0.02],
                 [-0.011, -0.02], [-0.011, 0.0], [-0.06, 0.0]]
  moving:
    name: peg                # 20 x 20 mm, body origin at its centre
    vertices: [[-0.01, -0.01], [0.01, -0.01], [0.01, 0.01], [-0.01, 0.01]]
  start:
    pose: {x_m: 0.0, y_m: 0.04, theta_deg: 45}   # above the hole, turned onto a corner
  goal:
    pose: {x_m: 0.0, y_m: -0.01, theta_deg: 0}   # square, on the bottom of the hole
demonstrations:
  - name: square-up-then-down-left-wall
    waypoints:
      - {x_m: 0.0, y_m: 0.04, theta_deg: 45}
      - {x_m: 0.0, y_m: 0.02, theta_deg: 0, speed_m_s: 0.03}                    # square up in the air
      - {x_m: -0.0025, y_m: -0.013, theta_deg: 0, speed_m_s: 0.01, force_n: 5}   # down along the left wall (1.5 mm into it), 3 mm below the bottom
  - name: corner-on-plate-turn-then-slide
    waypoints:
      - {x_m: 0.0, y_m: 0.04, theta_deg: 45}
      - {x_m: 0.02, y_m: 0.03, theta_deg: 45, speed_m_s: 0.03}                  # over the plate right of the hole
      - {x_m: 0.02, y_m: 0.012, theta_deg: 45, speed_m_s: 0.02, force_n: 4}     # lowest corner pressed on the plate top (2 mm beyond)
      - {x_m: 0.02, y_m: 0.008, theta_deg: 0, speed_m_s: 0.01, force_n: 4}      # turn square on the plate, pressing
      - {x_m: 0.0, y_m: 0.008, theta_deg: 0, speed_m_s: 0.015, force_n: 4}     # slide left until centred over the hole (it drops in 2 mm)
      - {x_m: 0.0015, y_m: -0.013, theta_deg: 0, speed_m_s: 0.01, force_n: 5}   # down, drifting onto the right wall, to the bottom
  - name: square-on-left-then-slide
    waypoints:
      - {x_m: 0.0, y_m: 0.04, theta_deg: 45}
      - {x_m: -0.02, y_m: 0.03, theta_deg: 0, speed_m_s: 0.03}
      - {x_m: -0.02, y_m: 0.008, theta_deg: 0, speed_m_s: 0.02, force_n: 4}     # bottom face on the plate left of the hole
      - {x_m: 0.0, y_m: 0.008, theta_deg: 0, speed_m_s: 0.015, force_n: 4}     # slide right until centred over the hole (it drops in 2 mm)
      - {x_m: -0.0015, y_m: -0.013, theta_deg: 0, speed_m_s: 0.01, force_n: 5}  # down, drifting onto the left wall, to the bottom
