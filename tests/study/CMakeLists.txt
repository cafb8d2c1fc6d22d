sfnn_test(study_test
  SOURCES fidelity_report_test.cc run_config_test.cc runner_test.cc statistics_test.cc
          thresholds_test.cc view_sweep_test.cc
  DEPS sfnn::study)

# The OMPL export read by OMPL's own tool (Debian's ompl-demos).
add_test(NAME study.ompl_export_reads_in_ompl_benchmark_statistics
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/ompl_export_test.py $<TARGET_FILE:sfnn-bench>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(study.ompl_export_reads_in_ompl_benchmark_statistics PROPERTIES TIMEOUT 600)

# The reduced Table II against the regression thresholds, as CI runs it.
add_test(NAME study.table2_ci_meets_the_thresholds
         COMMAND ${PROJECT_SOURCE_DIR}/scripts/ci_table2.sh ${CMAKE_BINARY_DIR}/ci_table2 $<TARGET_FILE:sfnn-bench>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(study.table2_ci_meets_the_thresholds PROPERTIES TIMEOUT 1200)

# scripts/slurm/table2.sbatch run as two array tasks and its merge step (and GNU parallel).
add_test(NAME study.slurm_shards_merge_to_the_one_process_run
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_shards_test.sh $<TARGET_FILE:sfnn-bench>)
set_tests_properties(study.slurm_shards_merge_to_the_one_process_run PROPERTIES TIMEOUT 600)

# scripts/trial_evidence.py on a hand-made run folder.
add_test(NAME study.trial_evidence_figures_by_hand
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/trial_evidence_test.py)

# scripts/trials_diff.py on hand-made trials.csv files.
add_test(NAME study.trials_diff_by_hand
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/trials_diff_test.py)

# scripts/plot_results.py: survival curve and paper table by hand, plots of a hand-made run.
add_test(NAME study.plot_results_by_hand
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_results_test.py)

# The README's Table II and ablation figures are the reference runs' (results/).
add_test(NAME study.readme_table2_is_the_reference_run
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readme_table2_test.py)

# scripts/plot_fidelity.py: the difficulty curve by hand and its picture.
add_test(NAME study.plot_fidelity_by_hand
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot_fidelity_test.py)
