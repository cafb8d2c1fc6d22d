# Structured-light depth noise for emulating the paper's Experiment 2 (real Structure Sensor).
# These are the built-in defaults of `--noise structured_light`.
noise:
  model: structured_light
  # sigma(z, theta) = constant + quadratic (z - reference_depth)^2
  #                   + angular / sqrt(z) * theta^2 / (pi/2 - theta)^2     [m]
  # (the form and coefficients Nguyen, Izadi and Lovell 2012 fitted to a PrimeSense sensor)
  axial_sigma:
    constant: 0.0012
    quadratic: 0.0019
    reference_depth: 0.4
    angular: 0.0001
  grazing_dropout:      # probability of no reading rises linearly between these incidence angles
    start_deg: 70
    full_deg: 85
  rust_dropout: 0.5     # probability of no reading on a rusty surface
  random_dropout: 0.0
  quantisation:         # disparity = focal_px * baseline / z, rounded to multiples of subpixel
    focal_px: 577.3
    baseline: 0.075     # m
    subpixel: 0.125     # px; 0 turns quantisation off
