# The laboratory tunnel of map (c) as a user's mesh: a PLY file with a ground-truth sidecar.
# This is the form for scanned or CAD environments: the mesh (PLY, OBJ or STL, in metres unless
# `scale` says otherwise) and a YAML sidecar listing its planes, tunnel and manholes; triangles
# are labelled by the sidecar plane they lie on. Made with
#   sfnn-bench scene --scene scenes/lab_c.yaml --out scenes/meshes
scene:
  name: lab_c_mesh
  description: simple laboratory tunnel loaded from a PLY mesh and a ground-truth sidecar
  default_view:
    eye: [0.5, 0, 0.5]
    target: [4, 0, 0.5]
  bases:
    - name: floor_centre
      point: [0.6, 0, 0]
      normal: [0, 0, 1]
      heading_deg: 0
  mesh:
    file: meshes/lab_c.ply
    ground_truth: meshes/lab_c.gt.yaml
    scale: 1.0              # metres per mesh unit
    label_tolerance: 0.005  # m: a triangle within this of a sidecar plane gets its label
