# Map (b) of the paper's Experiment 1: a field-like steel box girder. Each of the four walls is
# three plates lap-jointed along the tunnel, so about 12 approximately parallel planes (each plate
# tilted by up to 1 degree and offset by up to 4 mm), rivet rows on both sides of every joint and
# along every L-beam, rust patches (which the structured-light noise model drops readings on), and
# a manhole plate (a diaphragm across the tunnel) with an oval manhole.
#
# Dimensions: inside cross-section 1.8 m x 1.5 m, 12 m long; 16 mm rivet heads at 80 mm pitch;
# the diaphragm is 12 mm plate with a 500 x 700 mm oval access hole, 4.5 m from the start.
scene:
  name: girder_b
  description: field-like box girder with plate joints, rivets, rust and a manhole plate (paper Fig. 5b)
  default_view:
    eye: [1.8, 0.0, 0.75]   # on the centre line, 2.7 m before the manhole plate
    target: [4.5, 0.0, 0.75]
  bases:   # where the robot's base footpad can attach; the first is the default
    - name: floor_centre
      point: [1.0, 0.0, 0.0]   # on the floor, on the centre line
      normal: [0.0, 0.0, 1.0]
      heading_deg: 0     # robot forward = down the tunnel (+x)
    - name: floor_before_manhole   # 1.5 m before the diaphragm, 3 m from the open start
      point: [3.0, 0.0, 0.0]
      normal: [0.0, 0.0, 1.0]
      heading_deg: 0
  box_girder:
    tunnel:
      width: 1.8
      height: 1.5
      length: 12.0
    walls:
      plates_per_wall: 3   # 4 walls x 3 plates = 12 planes
      max_tilt_deg: 1.0
      max_offset: 0.004    # m
      lap: 0.04            # m
      seed: 7
    l_beams:
      leg: 0.10
      thickness: 0.010
    rivets:
      pitch: 0.08          # m along a row
      radius: 0.008        # m
      head_height: 0.007   # m
      l_beam_pitch: 0.15   # m
    rust:
      patches: 14
      min_radius: 0.08
      max_radius: 0.35
      cell: 0.05
      seed: 3
    manhole_plates:
      - x: 4.5
        thickness: 0.012
        hole_width: 0.5
        hole_height: 0.7
        hole_offset: [0.0, 0.0]   # (y, z) of the hole centre from the tunnel centre line, m
