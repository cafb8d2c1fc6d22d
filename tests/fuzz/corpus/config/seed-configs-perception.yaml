# Perception: depth image -> organised cloud -> normals -> planes -> areas -> PlaneSet.
# These are the built-in defaults of `sfnn-bench detect` and `detect-sweep` (--perception-config
# gives another file). Check a copy with `sfnn-bench validate FILE`.
perception:
  dropouts:                       # speckle filled before normals and planes (counts for a
    fill: true                    # plane's mask and area, not for its fit)
    radius: 3                     # pixels; filled only where valid pixels surround it
  normals:                        # PCL IntegralImageNormalEstimation, AVERAGE_3D_GRADIENT
    smoothing_size: 20            # window side, pixels (20 keeps normals within ~2 deg under
                                  # structured-light noise at 2.7 m)
    max_depth_change_factor: 0.02 # PCL's depth-edge factor: no window crosses a jump larger
                                  # than 2 * factor * (z + 1) between neighbouring pixels
    bands: 2                      # horizontal bands, one estimator each, run in parallel
    decimation: 2                 # normals on every 2nd pixel of every 2nd row (window scaled
                                  # to the same surface), each pixel taking its sample's: a
                                  # quarter of PCL's work, the frame within 20 ms on 2 cores
  planes:                         # region growing on the organised cloud
    min_inliers: 1500             # pixels
    angle_threshold_deg: 10       # pixel normal vs the region's plane
    distance_threshold: 0.008     # m; point-to-plane tolerance at depth z is
    distance_threshold_quadratic: 0.004   # distance_threshold + this * z^2 (m per m^2)
    seed_angle_deg: 5             # a seed's normal vs its neighbours' 4 pixels away
    refine_steps: 16              # pixel rings each region may claim by distance alone
  area:
    method: footprint             # footprint (fast, default) | mesh (OrganizedFastMesh) | both
  plane_set:
    merge: false                  # false: the latest scan's planes only (the paper's default)
    merge_angle_deg: 3
    merge_offset: 0.03            # m
