hds: 1
name: inclined-slot
description: >-
  A 10 x 40 mm tab carried down the axis of a 10.5 mm wide slot inclined 30° from vertical
  (down and to the right), 30 mm deep along its axis, until its end is on the slot's bottom
  (0.25 mm clearance each side).
scene:
  fixed:
    - name: plate
      # slot axis through (0, 0) on the top face, direction (sin 30°, -cos 30°); walls 5.25 mm
      # either side of it, bottom square to the axis 30 mm down it
      vertices: [[-0.05, -0.05], [0.06, -0.05], [0.06, 0.0], [0.006062, 0.0],
                 [0.019547, -0.023356], [0.010453, -0.028606], [-0.006062, 0.0], [-0.05, 0.0]]
  moving:
    name: tab
    # long axis along body y; at theta 30° the body's -y points down the slot
    vertices: [[-0.005, -0.02], [0.005, -0.02], [0.005, 0.02], [-0.005, 0.02]]
  start:
    pose: {x_m: -0.02, y_m: 0.034641, theta_deg: 30}   # 40 mm up the axis from the mouth
  goal:
    pose: {x_m: 0.005, y_m: -0.00866, theta_deg: 30}   # end face on the slot's bottom
# free motion lined up with the slot, over its mouth or in it, is its own state (1·mouth):
# reaching the bottom is then a transition out of it only, never out of free motion anywhere
refine:
  - {channel: region, regions: {mouth: {x_m: [-0.015, 0.009], y_m: [-0.012, 0.023]}}}
demonstrations:
  # down the axis: the tip well into the mouth, then on down to the bottom and press
  - name: on-axis
    waypoints:
      - {x_m: -0.02, y_m: 0.034641, theta_deg: 30}
      - {x_m: -0.006, y_m: 0.010392, theta_deg: 30, speed_m_s: 0.02}
      - {x_m: 0.0065, y_m: -0.011258, theta_deg: 30, speed_m_s: 0.01, force_n: 3}
  # into the mouth, then down along the lower (left) wall, pressed onto it, to the bottom
  - name: along-lower-wall
    waypoints:
      - {x_m: -0.02, y_m: 0.034641, theta_deg: 30}
      - {x_m: -0.006, y_m: 0.010392, theta_deg: 30, speed_m_s: 0.02}
      - {x_m: 0.004768, y_m: -0.012258, theta_deg: 30, speed_m_s: 0.01, force_n: 3}
  # the same along the upper (right) wall, starting 10° steeper and turning on the way in
  - name: along-upper-wall
    waypoints:
      - {x_m: -0.02, y_m: 0.034641, theta_deg: 20}
      - {x_m: -0.012, y_m: 0.020785, theta_deg: 30, speed_m_s: 0.02}
      - {x_m: -0.006, y_m: 0.010392, theta_deg: 30, speed_m_s: 0.01}
      - {x_m: 0.008232, y_m: -0.010258, theta_deg: 30, speed_m_s: 0.01, force_n: 3}
