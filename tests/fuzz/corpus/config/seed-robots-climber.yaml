# The 7-DOF inchworm climber of climber.urdf: which of its links are the base, the hand and the
# cameras, its default pose, and the bounding ellipsoid of every link (the paper's eq. 13).
#
# An ellipsoid is given in its link's frame: `centre` (m) and `semi_axes` (m) along the link
# frame's x, y, z, so a point p is inside when d^T diag(a^-2, b^-2, c^-2) d < 1 with
# d = X_WL^-1 p - centre. Loading checks that each ellipsoid encloses its link's collision
# geometry. The base footpad's ellipsoid reaches through the surface it stands on, so the base
# footpad is left out of eq. 13 and of robot-against-scene contacts (it is attached there); it
# is kept for contacts between the robot's own links.
robot:
  urdf: climber.urdf   # relative to this file
  frames:
    base: base_footpad
    hand: hand_footpad
    depth_camera: depth_camera_optical_frame
    rgb_camera: rgb_camera_optical_frame
  # Standing on the base, body upright, hand bent forward and the camera looking down the tunnel
  # (5 deg below the horizontal) from about 0.7 m above the floor.
  default_q_deg: [0, 0, 0, 45, 50, 0, 0]
  ellipsoids:
    - link: base_footpad
      centre: [0, 0, 0.025]
      semi_axes: [0.14, 0.14, 0.05]
    - link: base_turret
      centre: [0, 0, 0.05]
      semi_axes: [0.07, 0.07, 0.075]
    - link: shank_a
      centre: [0, 0, 0.15]
      semi_axes: [0.07, 0.07, 0.19]
    - link: thigh_a
      centre: [0, 0, 0.11]
      semi_axes: [0.07, 0.07, 0.14]
    - link: thigh_b
      centre: [0, 0, 0.11]
      semi_axes: [0.07, 0.07, 0.14]
    - link: shank_b
      centre: [0, 0, 0.15]
      semi_axes: [0.07, 0.07, 0.19]
    - link: hand_turret
      centre: [0, 0, 0.05]
      semi_axes: [0.07, 0.07, 0.075]
    - link: hand_footpad   # the plate, the toes and the camera housing
      centre: [0.015, 0, 0.025]
      semi_axes: [0.16, 0.14, 0.055]
