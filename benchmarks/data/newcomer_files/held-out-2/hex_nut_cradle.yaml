hds: 1
name: hex-nut-cradle
description: >
  A hexagonal nut (17.3 mm across flats) arrives corner-down and is turned flat-down
  into a half-hexagon cradle (1.5 mm larger circumradius) and pressed onto its bottom flat.
scene:
  fixed:
    - name: cradle           # block with a half-hex cavity open at the top (y = 0)
      vertices: [[-0.05, -0.025], [0.05, -0.025], [0.05, 0.0], [0.0115, 0.0],
                 [0.00575, -0.00996], [-0.00575, -0.00996], [-0.0115, 0.0], [-0.05, 0.0]]
  moving:
    name: nut                # regular hexagon, circumradius 10 mm, flats top and bottom at theta 0
    vertices: [[0.01, 0.0], [0.005, 0.00866], [-0.005, 0.00866], [-0.01, 0.0],
               [-0.005, -0.00866], [0.005, -0.00866]]
  start:
    pose: {x_m: 0.0, y_m: 0.03, theta_deg: 30}   # a corner pointing down
  goal:
    contacts: [[E, '5'], [F, '5']]               # nut's bottom flat (E-F) on the cradle's bottom (edge 5)
demonstrations:
  - name: turn-then-lower
    waypoints:
      - {x_m: 0.0, y_m: 0.03, theta_deg: 30}
      - {x_m: 0.0, y_m: 0.015, theta_deg: 0, speed_m_s: 0.03}                  # flat down, in the air
      - {x_m: 0.0, y_m: -0.004, theta_deg: 0, speed_m_s: 0.01, force_n: 5}      # seat is at y = -1.3 mm: press 2.7 mm beyond
  - name: corner-down-then-turn
    waypoints:
      - {x_m: 0.0, y_m: 0.03, theta_deg: 30}
      - {x_m: 0.0, y_m: -0.002, theta_deg: 30, speed_m_s: 0.01, force_n: 4}     # the lowest corner onto the bottom flat
      - {x_m: 0.0, y_m: -0.004, theta_deg: 0, speed_m_s: 0.005, force_n: 4}     # turn flat while pressing down
  - name: down-the-left-slant
    waypoints:
      - {x_m: 0.0, y_m: 0.03, theta_deg: 30}
      - {x_m: -0.004, y_m: 0.006, theta_deg: 0, speed_m_s: 0.03}               # lower-left flat just clear of the left slant
      - {x_m: -0.0015, y_m: -0.0045, theta_deg: 0, speed_m_s: 0.01, force_n: 5} # slide down the slant onto the bottom (past the seat along the slide: a steeper line left it stuck by friction)
