hds: 1
name: curved-guide
description: >-
  A block pushed along a floor and up a concave curved guide (a quarter circle of 60 mm radius
  in four flat segments), turning with it, then up the vertical wall under a stop lip.
scene:
  fixed:
    - name: guide
      # floor y = 0 up to x = 0; arc about (0, 0.06) through 4 chords to (0.06, 0.06); vertical
      # wall x = 0.06 up to the lip's underside at y = 0.10 (the lip reaches left to x = 0.03)
      vertices: [[-0.1, -0.02], [0.08, -0.02], [0.08, 0.11], [0.03, 0.11], [0.03, 0.1],
                 [0.06, 0.1], [0.06, 0.06], [0.05543, 0.03704], [0.04243, 0.01757],
                 [0.02296, 0.00457], [0.0, 0.0], [-0.1, 0.0]]
  moving:
    name: block
    vertices: [[-0.01, -0.006], [0.01, -0.006], [0.01, 0.006], [-0.01, 0.006]]
  start:
    pose: {x_m: -0.05, y_m: 0.04}
  goal:
    # turned 90 degrees: its bottom face on the wall, its front face under the lip
    pose: {x_m: 0.054, y_m: 0.09, theta_deg: 90}
demonstrations:
  # onto the floor, then along the arc (2-3 mm beyond its surface, turning with it) and up the wall
  - name: along-the-curve
    waypoints:
      - {x_m: -0.05, y_m: 0.04}                                              # where it starts
      - {x_m: -0.05, y_m: 0.003, speed_m_s: 0.03, force_n: 4}                # onto the floor, 3 mm below
      - {x_m: 0.0, y_m: 0.004, speed_m_s: 0.015, force_n: 4}                 # slide to the foot of the arc
      - {x_m: 0.0214, y_m: 0.0083, theta_deg: 22.5, speed_m_s: 0.01, force_n: 5}
      - {x_m: 0.0396, y_m: 0.0204, theta_deg: 45, speed_m_s: 0.01, force_n: 5}
      - {x_m: 0.0517, y_m: 0.0386, theta_deg: 67.5, speed_m_s: 0.01, force_n: 5}
      - {x_m: 0.056, y_m: 0.06, theta_deg: 90, speed_m_s: 0.01, force_n: 5}  # at the top of the arc
      - {x_m: 0.056, y_m: 0.093, theta_deg: 90, speed_m_s: 0.01, force_n: 5} # up the wall into the lip
  # turn in free space, go straight to the wall and slide up it under the lip
  - name: straight-to-the-wall
    waypoints:
      - {x_m: -0.05, y_m: 0.04}
      - {x_m: 0.045, y_m: 0.075, theta_deg: 90, speed_m_s: 0.03}             # free, beside the wall
      - {x_m: 0.057, y_m: 0.075, theta_deg: 90, speed_m_s: 0.01, force_n: 4} # onto the wall, 3 mm beyond
      - {x_m: 0.057, y_m: 0.093, theta_deg: 90, speed_m_s: 0.01, force_n: 5} # up it into the lip
