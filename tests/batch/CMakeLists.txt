# `vinesim regress` and `vinesim sweep` (issue 7): the metrics library in a
# gtest binary, and the commands run end to end as ctest scripts (exit codes,
# stdout/stderr patterns, files). Every run here is 0.5-20 s of simulated
# time so that the group stays short on 2 cores.
vinesim_add_test(batch_metrics_test metrics_test.cpp)
target_link_libraries(batch_metrics_test PRIVATE vine_batch)
target_compile_definitions(batch_metrics_test PRIVATE VINESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(VINESIM $<TARGET_FILE:vinesim>)
set(HERE ${CMAKE_CURRENT_SOURCE_DIR})
set(WORK ${CMAKE_CURRENT_BINARY_DIR})
set(EXPECT sh ${HERE}/expect.sh)

# The shipped regression suite passes.
add_test(NAME batch.regress_paper_gains
         COMMAND ${EXPECT} 0 "0 misses" "" ${VINESIM} regress ${PROJECT_SOURCE_DIR}/tests/regress/paper_gains.yaml
                 --jobs 2 --junit ${WORK}/paper_gains.junit.xml)
# A plain PI allowed to drive growth (the backdrive rule off) pays the tail
# out faster than the body can grow: slack appears and regress names it.
add_test(NAME batch.regress_bad_gains_miss_slack
         COMMAND ${EXPECT} 1 "slack_max_m .* MISS" "" ${VINESIM} regress ${HERE}/bad_gains.yaml
                 --junit ${WORK}/bad_gains.junit.xml)
add_test(NAME batch.regress_bad_case_file
         COMMAND ${EXPECT} 2 "" "bad_case\\.yaml:9:[0-9]+: error: .*unknown metric 'slack_maximum'"
                 ${VINESIM} regress ${HERE}/bad_case.yaml)
add_test(NAME batch.regress_bad_override
         COMMAND ${EXPECT} 2 "" "bad_case_override\\.yaml:7:[0-9]+: error: .*no_such_gain"
                 ${VINESIM} regress ${HERE}/bad_case_override.yaml)
add_test(NAME batch.regress_missing_file
         COMMAND ${EXPECT} 2 "" "no_such_cases\\.yaml:[0-9]+:[0-9]+: error" ${VINESIM} regress ${HERE}/no_such_cases.yaml)
add_test(NAME batch.regress_update_keeps_comments
         COMMAND sh ${HERE}/regress_update.sh ${VINESIM} ${PROJECT_SOURCE_DIR} ${WORK}/update)

add_test(NAME batch.sweep_jobs_shards_resume
         COMMAND sh ${HERE}/sweep_determinism.sh ${VINESIM} ${HERE}/tiny_sweep.yaml ${WORK}/sweep)
add_test(NAME batch.sweep_bad_file
         COMMAND ${EXPECT} 2 "" "bad_sweep\\.yaml:9:[0-9]+: error: .*must be a non-empty list"
                 ${VINESIM} sweep ${HERE}/bad_sweep.yaml --out ${WORK}/bad_sweep)
add_test(NAME batch.sweep_bad_shard
         COMMAND ${EXPECT} 2 "" "--shard:1:1: error" ${VINESIM} sweep ${HERE}/tiny_sweep.yaml --out ${WORK}/bad_shard
                 --shard 2/2)

# A tiny sweep as a Slurm job array on a one-node cluster; skipped (77) when
# slurm-wlm and munge are not installed or not root. About 15 s; the
# script's own bounded waits (30 + 30 + 60 s) fail, and stop the daemons,
# before ctest's timeout would kill it.
add_test(NAME batch.slurm_job_array
         COMMAND sh ${HERE}/slurm_sweep_test.sh ${VINESIM} ${HERE}/tiny_sweep.yaml ${WORK}/slurm)
set_tests_properties(batch.slurm_job_array PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
set_tests_properties(batch.sweep_jobs_shards_resume batch.regress_paper_gains PROPERTIES TIMEOUT 300)

# Heat map of a sweep metric over two swept parameters (gnuplot), from a
# fixed results table of tests/batch/tiny_sweep.yaml.
find_program(GNUPLOT gnuplot)
if(GNUPLOT)
  add_test(NAME batch.heatmap_png
           COMMAND sh ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh 0 "" ${CMAKE_CURRENT_BINARY_DIR}/heat.png
                   bash ${PROJECT_SOURCE_DIR}/scripts/plot_sweep_heatmap.sh ${CMAKE_CURRENT_SOURCE_DIR}/heatmap_results.csv
                   grown_length_m robot.controller.k_p_v_per_radps teleop.keyframes.start.speed
                   ${CMAKE_CURRENT_BINARY_DIR}/heat.png)
  add_test(NAME batch.heatmap_unknown_column_is_bad_input
           COMMAND sh ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh 2 "no column 'nope'" ""
                   bash ${PROJECT_SOURCE_DIR}/scripts/plot_sweep_heatmap.sh ${CMAKE_CURRENT_SOURCE_DIR}/heatmap_results.csv
                   nope robot.controller.k_p_v_per_radps teleop.keyframes.start.speed ${CMAKE_CURRENT_BINARY_DIR}/x.png)
endif()

# A sweep stopped by SIGTERM, then by SIGKILL, resumes to the results of an
# uninterrupted one (docs/batch.md, "Resume"): about 12 runs of 8 s.
add_test(NAME batch.sweep_kill_resume
         COMMAND sh ${HERE}/sweep_kill_resume.sh ${VINESIM} ${HERE}/kill_sweep.yaml ${WORK}/kill)
set_tests_properties(batch.sweep_kill_resume PROPERTIES TIMEOUT 300)
