hds: 1
name: block-down-wall
description: >-
  A 30 x 20 mm block pressed against the vertical face of a column and slid down it onto a
  separately placed floor plate; the plate stops 1.5 mm short of the column, so the block's
  bottom-right corner ends over the gap and its bottom face rests on the plate's edge corner.
scene:
  fixed:
    - name: column             # a-d, edges 1-4; edge 4 (d -> a) is the wall face at x = 0
      vertices: [[0.0, -0.015], [0.012, -0.015], [0.012, 0.07], [0.0, 0.07]]
    - name: floor-plate        # e-h, edges 5-8; edge 7 (g -> h) its top at y = 0, g its end
      vertices: [[-0.09, -0.015], [-0.0015, -0.015], [-0.0015, 0.0], [-0.09, 0.0]]
  moving:
    name: block
    # A bottom-left, B bottom-right, C top-right, D top-left; s1 bottom, s2 right face
    vertices: [[-0.015, -0.010], [0.015, -0.010], [0.015, 0.010], [-0.015, 0.010]]
  start:
    pose: {x_m: -0.05, y_m: 0.05, theta_deg: 0}
  goal:
    pose: {x_m: -0.015, y_m: 0.010, theta_deg: 0}   # right face on the column, bottom on the plate
demonstrations:
  # to the wall at mid-height, pressed into it 2.5 mm beyond, then down it and 3 mm into the
  # plate
  - name: wall-then-down
    waypoints:
      - {x_m: -0.05, y_m: 0.05}
      - {x_m: -0.020, y_m: 0.045, speed_m_s: 0.03}
      - {x_m: -0.0125, y_m: 0.045, speed_m_s: 0.01, force_n: 4}
      - {x_m: -0.0125, y_m: 0.007, speed_m_s: 0.01, force_n: 4}
  # tilted 10 deg: the bottom-right corner touches the wall first, then turn flush against it
  # while pressing, then slide down
  - name: corner-touch-flush
    waypoints:
      - {x_m: -0.05, y_m: 0.05, theta_deg: 10}
      - {x_m: -0.022, y_m: 0.045, theta_deg: 10, speed_m_s: 0.03}
      - {x_m: -0.0145, y_m: 0.045, theta_deg: 10, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.0125, y_m: 0.045, theta_deg: 0, speed_m_s: 0.005, force_n: 3}
      - {x_m: -0.0125, y_m: 0.007, speed_m_s: 0.01, force_n: 4}
  # onto the wall lower down on a diagonal, down it quickly, slowly the last 6 mm
  - name: diagonal-slow-landing
    waypoints:
      - {x_m: -0.05, y_m: 0.05}
      - {x_m: -0.0125, y_m: 0.030, speed_m_s: 0.02, force_n: 4}
      - {x_m: -0.0125, y_m: 0.013, speed_m_s: 0.02, force_n: 4}
      - {x_m: -0.0125, y_m: 0.007, speed_m_s: 0.004, force_n: 4}
