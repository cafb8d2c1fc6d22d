# Key-feature detectors: the tunnel template and the manhole plate. These are the built-in
# defaults of `sfnn-bench detect` and `detect-sweep` (--detection-config gives another file).
# The detectors know no scene: only these plausible bounds (the paper: "the dimensions and length
# of the tunnel are initially unknown to the detection process").
detection:
  tunnel:
    min_wall_area: 0.15             # m^2; smaller planes are ignored
    wall_merge_angle_deg: 3         # planes this parallel and this close form one wall
    wall_merge_offset: 0.03         # m
    opposite_tolerance_deg: 5       # opposite walls: normals anti-parallel within this
    perpendicular_tolerance_deg: 5  # the two wall pairs: perpendicular within this
    width: [0.8, 3.0]               # m, expected wall-to-wall width (the more horizontal pair)
    height: [0.8, 3.0]              # m, expected floor-to-roof height
  manhole:
    min_plate_area: 0.1             # m^2
    plate_merge_angle_deg: 3        # planes this parallel and this close to a plate are
    plate_merge_offset: 0.03        # m; pieces of it, split off by the region growing
    across_tolerance_deg: 45        # plate normal vs the tunnel axis (or the view, before a
                                    # tunnel is known)
    min_hole_pixels: 200            # smaller holes in a plate's mask are noise
    min_edge_points: 40             # hole-edge points needed to fit an ellipse (at least 5)
    max_ams_disagreement: 0.15      # fitEllipse vs fitEllipseAMS, centre and axes, relative
    # Confidence test; a candidate that fails it still reports its centre p_mc (eq. 10).
    semi_major: [0.2, 0.6]          # m, expected
    semi_minor: [0.15, 0.45]        # m, expected
    max_residual: 0.012             # m, rms distance of the edge points from the ellipse
