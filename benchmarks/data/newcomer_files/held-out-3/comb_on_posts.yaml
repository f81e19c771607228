hds: 1
name: comb-on-posts
description: >-
  A comb-like part with three fingers lowered onto two posts of a base, the posts entering the
  two slots between the fingers (1.5 mm clearance per side); the fingers seat on the base.
scene:
  fixed:
    - name: base
      # posts 6 mm wide, 15 mm tall, centred at x = -0.02 and x = 0.02
      vertices: [[-0.08, -0.03], [0.08, -0.03], [0.08, 0.0], [0.023, 0.0], [0.023, 0.015],
                 [0.017, 0.015], [0.017, 0.0], [-0.017, 0.0], [-0.017, 0.015], [-0.023, 0.015],
                 [-0.023, 0.0], [-0.08, 0.0]]
  moving:
    name: comb
    # 80 mm wide; slots 9 mm wide, 18 mm deep at x = ±0.02; body origin at the middle finger's tip
    vertices: [[-0.04, 0.0], [-0.0245, 0.0], [-0.0245, 0.018], [-0.0155, 0.018], [-0.0155, 0.0],
               [0.0155, 0.0], [0.0155, 0.018], [0.0245, 0.018], [0.0245, 0.0], [0.04, 0.0],
               [0.04, 0.03], [-0.04, 0.03]]
  start:
    pose: {x_m: 0.003, y_m: 0.04}
  goal:
    pose: {x_m: 0.0, y_m: 0.0, theta_deg: 0}   # fingers on the base, posts in the slots
demonstrations:
  - name: straight-down
    waypoints:
      - {x_m: 0.003, y_m: 0.04}
      - {x_m: 0.0, y_m: 0.022, speed_m_s: 0.03}                     # 7 mm above the posts, aligned
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.01, force_n: 4}        # down onto the base: press
  - name: land-on-post-then-slide
    waypoints:
      - {x_m: 0.003, y_m: 0.04}
      - {x_m: 0.006, y_m: 0.02, speed_m_s: 0.03}
      - {x_m: 0.006, y_m: 0.012, speed_m_s: 0.01, force_n: 3}       # middle finger lands on the right post's top
      - {x_m: -0.001, y_m: 0.0135, speed_m_s: 0.005, force_n: 3}    # slide left until it drops off the post
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.01, force_n: 4}
  - name: tilted
    waypoints:
      - {x_m: 0.003, y_m: 0.04, theta_deg: 4}
      - {x_m: 0.0, y_m: 0.022, theta_deg: 4, speed_m_s: 0.03}
      - {x_m: 0.0, y_m: 0.008, theta_deg: 4, speed_m_s: 0.01}
      - {x_m: 0.0, y_m: -0.003, theta_deg: 0, speed_m_s: 0.008, force_n: 4}
