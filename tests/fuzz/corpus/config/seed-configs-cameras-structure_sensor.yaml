# Structure Sensor (Occipital), as mounted in the robot's hand: 640 x 480 depth, about 58 degrees
# horizontal field of view, 0.4-3.5 m working range. These are the built-in defaults of
# `sfnn-bench scan`; copy this file to describe another camera.
camera:
  width: 640
  height: 480
  horizontal_fov_deg: 58.0   # square pixels, centred principal point; or give K: [fx,0,cx, 0,fy,cy, 0,0,1]
  min_range: 0.4             # m, depth along the optical axis
  max_range: 3.5             # m
