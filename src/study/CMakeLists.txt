# The study: many trials run and reported. Run configs and their variants and factors,
# scheduling (threads, shards, resume, merge), the records and their CSV, statistics, Table II,
# the fidelity reports, thresholds, provenance, the OMPL export, view sweeps. It uses the
# simulation, never the reverse.
sfnn_library(study
  SOURCES
    difficulty_report.cc
    fidelity_report.cc
    ompl_export.cc
    provenance.cc
    records.cc
    run_config.cc
    run_scenarios.cc
    run_starts.cc
    run_tables.cc
    runner.cc
    schedule.cc
    statistics.cc
    table2_report.cc
    thresholds.cc
    view_sweep.cc
    view_sweep_files.cc
  PUBLIC_DEPS sfnn::simulation)
