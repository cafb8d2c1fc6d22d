ground_truth:
  parts:
    - id: 1
      name: floor.plate1
      kind: wall_plate
      plane:
        normal: [0, 0, 1]
        offset: 0
        centre: [5, 0, 0]
        u_axis: [1, 0, 0]
        half_size: [5, 0.9500000000000001]
        area: 18
    - id: 2
      name: left_wall.plate1
      kind: wall_plate
      plane:
        normal: [0, -1, 0]
        offset: -0.9
        centre: [5, 0.9, 0.75]
        u_axis: [1, 0, 0]
        half_size: [5, 0.8]
        area: 15
    - id: 3
      name: roof.plate1
      kind: wall_plate
      plane:
        normal: [0, 0, -1]
        offset: -1.5
        centre: [5, 0, 1.5]
        u_axis: [1, 0, 0]
        half_size: [5, 0.9500000000000001]
        area: 18
    - id: 4
      name: right_wall.plate1
      kind: wall_plate
      plane:
        normal: [0, 1, 0]
        offset: -0.9
        centre: [5, -0.9, 0.75]
        u_axis: [1, 0, 0]
        half_size: [5, 0.8]
        area: 15
    - id: 5
      name: l_beam.floor-left_wall.a.face
      kind: l_beam
      plane:
        normal: [0, 0, 1]
        offset: 0.01
        centre: [5, 0.845, 0.01]
        u_axis: [1, 0, 0]
        half_size: [5, 0.045000000000000005]
        area: 0.9000000000000001
    - id: 6
      name: l_beam.floor-left_wall.a.edge
      kind: l_beam
      plane:
        normal: [0, -1, 0]
        offset: -0.8
        centre: [5, 0.8, 0.005]
        u_axis: [1, 0, 0]
        half_size: [5, 0.005]
        area: 0.1
    - id: 7
      name: l_beam.floor-left_wall.b.face
      kind: l_beam
      plane:
        normal: [0, -1, 0]
        offset: -0.89
        centre: [5, 0.89, 0.055]
        u_axis: [1, 0, 0]
        half_size: [5, 0.045000000000000005]
        area: 0.9000000000000001
    - id: 8
      name: l_beam.floor-left_wall.b.edge
      kind: l_beam
      plane:
        normal: [0, 0, 1]
        offset: 0.1
        centre: [5, 0.895, 0.1]
        u_axis: [1, 0, 0]
        half_size: [5, 0.005]
        area: 0.1
    - id: 9
      name: l_beam.left_wall-roof.a.face
      kind: l_beam
      plane:
        normal: [0, -1, 0]
        offset: -0.8900000000000003
        centre: [5, 0.8900000000000003, 1.445]
        u_axis: [1, 0, 0]
        half_size: [5, 0.045000000000000005]
        area: 0.9000000000000001
    - id: 10
      name: l_beam.left_wall-roof.a.edge
      kind: l_beam
      plane:
        normal: [0, 0, -1]
        offset: -1.4
        centre: [5, 0.8950000000000004, 1.4]
        u_axis: [1, 0, 0]
        half_size: [5, 0.005]
        area: 0.1
    - id: 11
      name: l_beam.left_wall-roof.b.face
      kind: l_beam
      plane:
        normal: [0, 0, -1]
        offset: -1.49
        centre: [5, 0.8450000000000003, 1.49]
        u_axis: [1, 0, 0]
        half_size: [5, 0.045000000000000005]
        area: 0.9000000000000001
    - id: 12
      name: l_beam.left_wall-roof.b.edge
      kind: l_beam
      plane:
        normal: [0, -1, 0]
        offset: -0.8000000000000004
        centre: [5, 0.8000000000000004, 1.495]
        u_axis: [1, 0, 0]
        half_size: [5, 0.005]
        area: 0.1
    - id: 13
      name: l_beam.roof-right_wall.a.face
      kind: l_beam
      plane:
        normal: [0, 0, -1]
        offset: -1.49
        centre: [5, -0.845, 1.49]
        u_axis: [1, 0, 0]
        half_size: [5, 0.045000000000000005]
        area: 0.9000000000000001
    - id: 14
      name: l_beam.roof-right_wall.a.edge
      kind: l_beam
      plane:
        normal: [0, 1, 0]
        offset: -0.8
        centre: [5, -0.8, 1.495]
        u_axis: [1, 0, 0]
        half_size: [5, 0.005]
        area: 0.1
    - id: 15
      name: l_beam.roof-right_wall.b.face
      kind: l_beam
      plane:
        normal: [0, 1, 0]
        offset: -0.89
        centre: [5, -0.89, 1.445]
        u_axis: [1, 0, 0]
        half_size: [5, 0.045000000000000005]
        area: 0.9000000000000001
    - id: 16
      name: l_beam.roof-right_wall.b.edge
      kind: l_beam
      plane:
        normal: [0, 0, -1]
        offset: -1.4
        centre: [5, -0.895, 1.4]
        u_axis: [1, 0, 0]
        half_size: [5, 0.005]
        area: 0.1
    - id: 17
      name: l_beam.right_wall-floor.a.face
      kind: l_beam
      plane:
        normal: [0, 1, 0]
        offset: -0.8900000000000003
        centre: [5, -0.8900000000000003, 0.055]
        u_axis: [1, 0, 0]
        half_size: [5, 0.045000000000000005]
        area: 0.9000000000000001
    - id: 18
      name: l_beam.right_wall-floor.a.edge
      kind: l_beam
      plane:
        normal: [0, 0, 1]
        offset: 0.1
        centre: [5, -0.8950000000000004, 0.1]
        u_axis: [1, 0, 0]
        half_size: [5, 0.005]
        area: 0.1
    - id: 19
      name: l_beam.right_wall-floor.b.face
      kind: l_beam
      plane:
        normal: [0, 0, 1]
        offset: 0.01
        centre: [5, -0.8450000000000003, 0.01]
        u_axis: [1, 0, 0]
        half_size: [5, 0.045000000000000005]
        area: 0.9000000000000001
    - id: 20
      name: l_beam.right_wall-floor.b.edge
      kind: l_beam
      plane:
        normal: [0, 1, 0]
        offset: -0.8000000000000004
        centre: [5, -0.8000000000000004, 0.005]
        u_axis: [1, 0, 0]
        half_size: [5, 0.005]
        area: 0.1
  tunnel:
    axis: [1, 0, 0]
    centre: [5, 0, 0.75]
    width_axis: [0, 1, 0]
    width: 1.8
    height: 1.5
    length: 10
