# Map (a) of the paper's Experiment 1: a simple tunnel of four parallel walls joined by L-beams
# at the corners, no manhole, no rivets, no rust.
#
# Dimensions: inside cross-section 1.8 m wide x 1.5 m high, the size class of the steel box-girder
# cells inspection climbers are deployed in (large enough for the 1.3 m robot to turn, small
# enough that a 0.4-3.5 m depth camera sees opposite walls); 10 m long. L-beams are 100 x 10 mm
# equal-leg angles along all four corners.
scene:
  name: tunnel_a
  description: simple steel box-girder tunnel, four walls and corner L-beams (paper Fig. 5a)
  default_view:
    eye: [0.6, 0.0, 0.75]   # near the open start, on the centre line
    target: [6.0, 0.0, 0.75]
  bases:   # where the robot's base footpad can attach; the first is the default
    - name: floor_centre
      point: [1.0, 0.0, 0.0]   # on the floor, on the centre line
      normal: [0.0, 0.0, 1.0]
      heading_deg: 0     # robot forward = down the tunnel (+x)
    - name: floor_mid        # half way along the tunnel: 5 m of tunnel on either side
      point: [5.0, 0.0, 0.0]
      normal: [0.0, 0.0, 1.0]
      heading_deg: 0
  box_girder:
    tunnel:
      width: 1.8    # m, wall to wall (y)
      height: 1.5   # m, floor to roof (z)
      length: 10.0  # m, along x
    walls:
      plates_per_wall: 1
    l_beams:
      leg: 0.10        # m
      thickness: 0.010 # m
