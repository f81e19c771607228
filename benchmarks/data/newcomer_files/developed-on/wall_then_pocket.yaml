hds: 1
name: wall-then-pocket
description: >-
  A 30 x 15 mm block slid to the right along the top face of a fixture (pressed onto it) to
  the end stop, then dropped into the 30.6 mm wide, 8 mm deep pocket at the end of that face
  (0.3 mm clearance each side).
scene:
  fixed:
    - name: fixture
      # the wall face is y = 0 from x = -0.12 to 0; the pocket x = 0 … 0.0306, bottom y = -0.008;
      # its far side rises 10 mm above the wall face as an end stop
      vertices: [[-0.12, -0.03], [0.06, -0.03], [0.06, 0.01], [0.0306, 0.01], [0.0306, -0.008],
                 [0.0, -0.008], [0.0, 0.0], [-0.12, 0.0]]
  moving:
    name: block
    vertices: [[-0.015, -0.0075], [0.015, -0.0075], [0.015, 0.0075], [-0.015, 0.0075]]
  start:
    pose: {x_m: -0.08, y_m: 0.04}
  goal:
    pose: {x_m: 0.0153, y_m: -0.0005}     # in the pocket, on its bottom
demonstrations:
  # down onto the wall face, slide right pressed onto it into the end stop, then down the
  # stop's face into the pocket (pressed right and down)
  - name: slide-then-drop
    waypoints:
      - {x_m: -0.08, y_m: 0.04}
      - {x_m: -0.08, y_m: 0.0045, speed_m_s: 0.03, force_n: 4}
      - {x_m: 0.019, y_m: 0.0045, speed_m_s: 0.02, force_n: 4}
      - {x_m: 0.018, y_m: -0.0035, speed_m_s: 0.01, force_n: 4}
  # touch down with the block tilted (right corner first), level it on the face, slide
  # slowly, stopping short of the pocket, then on into the stop and down
  - name: tilted-touch
    waypoints:
      - {x_m: -0.08, y_m: 0.04, theta_deg: -10}
      - {x_m: -0.08, y_m: 0.0115, theta_deg: -10, speed_m_s: 0.03, force_n: 3}
      - {x_m: -0.08, y_m: 0.0045, theta_deg: 0, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.02, y_m: 0.0045, speed_m_s: 0.03, force_n: 4}
      - {x_m: 0.019, y_m: 0.0045, speed_m_s: 0.01, force_n: 4}
      - {x_m: 0.018, y_m: -0.0035, speed_m_s: 0.01, force_n: 4}
