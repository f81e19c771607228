hds: 1
name: sliding-door-tracks
description: >-
  A sliding door (6 mm panel, 80 mm tall, seen edge-on) hung in its tracks: top edge tilted up
  into the deep top channel, lifted, swung upright over the bottom track's lip, and lowered into
  the shallow bottom channel (2 mm clearance per side there, 3.5 mm in the top channel).
scene:
  fixed:
    - name: top-track
      # channel 13 mm wide, mouth at y = 0.07, ceiling at y = 0.092
      vertices: [[-0.025, 0.07], [-0.0065, 0.07], [-0.0065, 0.092], [0.0065, 0.092],
                 [0.0065, 0.07], [0.025, 0.07], [0.025, 0.1], [-0.025, 0.1]]
    - name: bottom-track
      # channel 10 mm wide, 5 mm deep, floor at y = 0
      vertices: [[-0.008, -0.02], [0.008, -0.02], [0.008, 0.005], [0.005, 0.005], [0.005, 0.0],
                 [-0.005, 0.0], [-0.005, 0.005], [-0.008, 0.005]]
  moving:
    name: door
    # body origin at the middle of the top edge (the door turns about its top)
    vertices: [[-0.003, -0.08], [0.003, -0.08], [0.003, 0.0], [-0.003, 0.0]]
  start:
    pose: {x_m: -0.02, y_m: 0.05, theta_deg: -13}
  goal:
    contacts: [[A, '13'], [B, '13']]   # bottom edge on the bottom channel's floor
demonstrations:
  - name: tilt-lift-swing-drop
    waypoints:
      - {x_m: -0.02, y_m: 0.05, theta_deg: -13}
      - {x_m: 0.0021, y_m: 0.07, theta_deg: -13, speed_m_s: 0.03}               # top at the channel mouth, bottom out beside the lip
      - {x_m: 0.0021, y_m: 0.089, theta_deg: -13, speed_m_s: 0.02}              # lift: bottom now 4 mm above the lip
      - {x_m: 0.0, y_m: 0.089, theta_deg: 0, speed_m_s: 0.01}                   # swing upright over the lip
      - {x_m: 0.0, y_m: 0.077, theta_deg: 0, speed_m_s: 0.01, force_n: 4}       # lower onto the floor: press
  - name: lift-to-ceiling
    waypoints:
      - {x_m: -0.02, y_m: 0.05, theta_deg: -13}
      - {x_m: 0.0021, y_m: 0.07, theta_deg: -13, speed_m_s: 0.03}
      - {x_m: 0.0021, y_m: 0.094, theta_deg: -13, speed_m_s: 0.015, force_n: 2}  # up until the top corner touches the ceiling
      - {x_m: 0.0, y_m: 0.089, theta_deg: 0, speed_m_s: 0.01}
      - {x_m: 0.0, y_m: 0.077, theta_deg: 0, speed_m_s: 0.01, force_n: 4}
  - name: steeper-tilt
    waypoints:
      - {x_m: -0.02, y_m: 0.05, theta_deg: -13}
      - {x_m: 0.0024, y_m: 0.07, theta_deg: -15, speed_m_s: 0.03}
      - {x_m: 0.0024, y_m: 0.089, theta_deg: -15, speed_m_s: 0.02}
      - {x_m: 0.0, y_m: 0.089, theta_deg: 0, speed_m_s: 0.01}
      - {x_m: 0.0, y_m: 0.077, theta_deg: 0, speed_m_s: 0.01, force_n: 4}
