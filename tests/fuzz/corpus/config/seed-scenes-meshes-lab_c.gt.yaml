ground_truth:
  parts:
    - id: 1
      name: floor.plate1
      kind: wall_plate
      plane:
        normal: [0, 0, 1]
        offset: 0
        centre: [2, 0, 0]
        u_axis: [1, 0, 0]
        half_size: [2, 0.65]
        area: 4.8
    - id: 2
      name: left_wall.plate1
      kind: wall_plate
      plane:
        normal: [0, -1, 0]
        offset: -0.6
        centre: [2, 0.6, 0.5]
        u_axis: [1, 0, 0]
        half_size: [2, 0.55]
        area: 4
    - id: 3
      name: roof.plate1
      kind: wall_plate
      plane:
        normal: [0, 0, -1]
        offset: -1
        centre: [2, 0, 1]
        u_axis: [1, 0, 0]
        half_size: [2, 0.65]
        area: 4.8
    - id: 4
      name: right_wall.plate1
      kind: wall_plate
      plane:
        normal: [0, 1, 0]
        offset: -0.6
        centre: [2, -0.6, 0.5]
        u_axis: [1, 0, 0]
        half_size: [2, 0.55]
        area: 4
  tunnel:
    axis: [1, 0, 0]
    centre: [2, 0, 0.5]
    width_axis: [0, 1, 0]
    width: 1.2
    height: 1
    length: 4
