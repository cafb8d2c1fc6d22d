# Map (d) of the paper's Experiment 2: the laboratory replica of a field tunnel, with rivets and a
# nearby manhole plate. Inside 1.4 m x 1.2 m, 5 m long, two plates per wall with riveted lap
# joints, corner angles, light rust, and a diaphragm with a 450 x 600 mm oval manhole at 2.6 m.
scene:
  name: replica_d
  description: replica field tunnel with rivets and a nearby manhole plate (paper Fig. 5d)
  default_view:
    eye: [0.5, 0.0, 0.6]
    target: [2.6, 0.0, 0.6]
  bases:   # where the robot's base footpad can attach; the first is the default
    - name: floor_centre
      point: [0.6, 0.0, 0.0]   # on the floor, on the centre line
      normal: [0.0, 0.0, 1.0]
      heading_deg: 0     # robot forward = down the tunnel (+x)
    - name: floor_before_manhole   # 1 m before the manhole plate
      point: [1.6, 0.0, 0.0]
      normal: [0.0, 0.0, 1.0]
      heading_deg: 0
  box_girder:
    tunnel:
      width: 1.4
      height: 1.2
      length: 5.0
    walls:
      plates_per_wall: 2
      max_tilt_deg: 0.5
      max_offset: 0.003
      lap: 0.04
      seed: 11
    l_beams:
      leg: 0.08
      thickness: 0.008
    rivets:
      pitch: 0.07
      radius: 0.008
      head_height: 0.006
      l_beam_pitch: 0.12
    rust:
      patches: 5
      min_radius: 0.05
      max_radius: 0.2
      cell: 0.05
      seed: 5
    manhole_plates:
      - x: 2.6
        thickness: 0.010
        hole_width: 0.45
        hole_height: 0.6
