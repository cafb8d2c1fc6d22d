# The study: many trials run and reported. Run configs and their variants and factors,
# scheduling (threads, shards, resume, merge), the records and their CSV, statistics, Table II,
# the fidelity reports, thresholds, provenance, the OMPL export, view sweeps. It uses the
# simulation, never the reverse.
sfnn_library(study
  SOURCES
    fidelity_report.cc
    ompl_export.cc
    provenance.cc
    records.cc
    run_config.cc
    runner.cc
    statistics.cc
    table2_report.cc
    thresholds.cc
    view_sweep.cc
  PUBLIC_DEPS sfnn::simulation)
