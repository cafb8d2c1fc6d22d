# Map (c) of the paper's Experiment 2: the simple laboratory tunnel of four parallel walls
# (plywood and steel sheet in the paper's lab; flat here). Inside 1.2 m x 1.0 m, 4 m long.
# Use the structured_light noise model to emulate the real sensor of Experiment 2.
scene:
  name: lab_c
  description: simple laboratory tunnel, four parallel walls (paper Fig. 5c)
  default_view:
    eye: [0.5, 0.0, 0.5]
    target: [4.0, 0.0, 0.5]
  bases:   # where the robot's base footpad can attach; the first is the default
    - name: floor_centre
      point: [0.6, 0.0, 0.0]   # on the floor, on the centre line
      normal: [0.0, 0.0, 1.0]
      heading_deg: 0     # robot forward = down the tunnel (+x)
    - name: right_wall   # on the side wall, the robot's forward (the centre toe) into the tunnel
      point: [1.5, -0.6, 0.5]
      normal: [0.0, 1.0, 0.0]
      heading_deg: 0
  box_girder:
    tunnel:
      width: 1.2
      height: 1.0
      length: 4.0
