hds: 1
name: tee-between-blocks
description: >-
  A T-shaped part (50 x 8 mm crossbar, 11 x 20 mm stem) lowered stem-first into the 12 mm gap
  between two separately placed blocks until its crossbar rests on both block tops
  (0.5 mm clearance each side of the stem).
scene:
  fixed:
    - name: left_block
      vertices: [[-0.045, -0.03], [-0.006, -0.03], [-0.006, 0.0], [-0.045, 0.0]]
    - name: right_block
      vertices: [[0.006, -0.03], [0.045, -0.03], [0.045, 0.0], [0.006, 0.0]]
  moving:
    name: tee
    # body origin: middle of the crossbar's underside
    vertices: [[-0.0055, -0.02], [0.0055, -0.02], [0.0055, 0.0], [0.025, 0.0], [0.025, 0.008],
               [-0.025, 0.008], [-0.025, 0.0], [-0.0055, 0.0]]
  start:
    pose: {x_m: -0.015, y_m: 0.05}
  goal:
    pose: {x_m: 0.0, y_m: 0.0}    # crossbar on both block tops
  variation:
    # the blocks are doweled to the bench: placed to 0.3 mm, not the default 1 mm, so the
    # 1 mm of total clearance cannot close up
    placement_error_m: 0.0003
# free motion with the stem over the gap is its own state (1·over_gap): going into the gap
# is a transition out of it only
refine:
  - {channel: region, regions: {over_gap: {x_m: [-0.004, 0.004], y_m: [0.0, 0.03]}}}
demonstrations:
  # stem tip onto the left block's top, slide right pressing down until the stem drops into
  # the gap and meets the right block's wall, then down that wall until the crossbar lands
  - name: slide-off-left
    waypoints:
      - {x_m: -0.015, y_m: 0.05}
      - {x_m: -0.015, y_m: 0.017, speed_m_s: 0.03, force_n: 3}
      - {x_m: 0.003, y_m: 0.017, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.002, y_m: -0.003, speed_m_s: 0.01, force_n: 4}
  # the same from the right block, sliding left and down the left block's wall
  - name: slide-off-right
    waypoints:
      - {x_m: -0.015, y_m: 0.05}
      - {x_m: 0.015, y_m: 0.05, speed_m_s: 0.04}
      - {x_m: 0.015, y_m: 0.017, speed_m_s: 0.03, force_n: 3}
      - {x_m: -0.003, y_m: 0.017, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.002, y_m: -0.003, speed_m_s: 0.01, force_n: 4}
  # tilted: the stem's corner into the gap first, straightened against the left wall
  - name: tilted-entry
    waypoints:
      - {x_m: -0.015, y_m: 0.05, theta_deg: 8}
      - {x_m: -0.001, y_m: 0.025, theta_deg: 8, speed_m_s: 0.03}
      - {x_m: -0.003, y_m: 0.012, theta_deg: 0, speed_m_s: 0.008, force_n: 3}
      - {x_m: -0.002, y_m: -0.003, speed_m_s: 0.01, force_n: 4}
