# Box girders like the paper's map (b), girder_b: a field-like girder with plate joints, rivets,
# rust and manhole plates, its every dimension drawn. `sfnn-bench scene --family
# families/girder_b_like.yaml --index I --out DIR` exports scene I; each is drawn from its own
# stream (seed, I). The ranges, and why:
#   tunnel: bridge box girders a climber can enter span about 1.5-2.4 m wide and 1.2-2.0 m tall
#     inside (girder_b is 1.8 x 1.5 m); 9-15 m between diaphragms or ends.
#   walls: 2-4 plates a wall, tilted up to 1.5 degrees and offset up to 6 mm, as rolled plate
#     and its erection tolerances (girder_b: 3, 1 degree, 4 mm).
#   rivets: 60-100 mm pitch, 6-10 mm heads (girder_b: 80 mm, 8 mm).
#   manhole plates: 1 or 2 diaphragms, the first 3.5-6 m in, 3-5 m apart, 10-16 mm plate, with
#     access holes of 450-600 mm by 600-800 mm (girder_b: 500 x 700 mm) set up to 0.1 m off the
#     centre line.
#   base: on the floor's centre line 1-3 m before the first plate (girder_b's second base: 1.5 m).
family:
  name: girder_b_like
  description: field-like box girders around the paper's map (b)
  seed: 11
  tunnel:
    width: [1.5, 2.4]
    height: [1.2, 2.0]
    length: [9.0, 15.0]
  walls:
    plates_per_wall: [2, 4]
    max_tilt_deg: [0.0, 1.5]
    max_offset: [0.0, 0.006]
    lap: 0.04
  l_beams:
    leg: [0.08, 0.12]
    thickness: 0.010
  rivets:
    pitch: [0.06, 0.10]
    radius: [0.006, 0.010]
    head_height: 0.007
    l_beam_pitch: [0.12, 0.20]
  rust:
    patches: [5, 20]
    min_radius: 0.08
    max_radius: [0.2, 0.4]
    cell: 0.05
  manhole_plates:
    count: [1, 2]
    first_x: [3.5, 6.0]
    spacing: [3.0, 5.0]
    thickness: [0.010, 0.016]
    hole_width: [0.45, 0.60]
    hole_height: [0.60, 0.80]
    hole_offset: {y: [-0.1, 0.1], z: [-0.1, 0.1]}
  base:
    before_first_plate: [1.0, 3.0]
