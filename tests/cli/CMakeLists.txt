# Command-line behaviour (SPEC "CLI"): exit codes and outputs of the vinesim
# executable, checked by running it. expect_exit.sh asserts the exit code and,
# optionally, a pattern on stderr or a file the command must write.
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
set(VINESIM $<TARGET_FILE:vinesim>)

add_test(NAME cli.version COMMAND sh ${EXPECT} 0 "" "" ${VINESIM} --version)
add_test(NAME cli.help COMMAND sh ${EXPECT} 0 "" "" ${VINESIM} --help)
add_test(NAME cli.unknown_command_is_bad_input
         COMMAND sh ${EXPECT} 2 "error" "" ${VINESIM} no-such-command)
add_test(NAME cli.demo_bad_robot_is_bad_input
         COMMAND sh ${EXPECT} 2 "competition" "" ${VINESIM} demo-controller --robot tricycle)
add_test(NAME cli.demo_writes_trajectory
         COMMAND sh ${EXPECT} 0 "" ${CMAKE_CURRENT_BINARY_DIR}/demo.csv
                 ${VINESIM} demo-controller --duration 1.5 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/demo.csv)
add_test(NAME cli.validate_shipped_scenes
         COMMAND sh ${EXPECT} 0 "" "" ${VINESIM} validate
                 ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml ${PROJECT_SOURCE_DIR}/scenes/chavin_location1.yaml
                 ${PROJECT_SOURCE_DIR}/scenes/chavin_location2.yaml ${PROJECT_SOURCE_DIR}/scenes/chavin_location3.yaml)
add_test(NAME cli.validate_missing_file_is_bad_input
         COMMAND sh ${EXPECT} 2 "no-such-scene.yaml:1:1: error" "" ${VINESIM} validate no-such-scene.yaml)
add_test(NAME cli.run_unknown_set_path_is_bad_input
         COMMAND sh ${EXPECT} 2 "error" "" ${VINESIM} run ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml
                 --set no.such.path=1 --out ${CMAKE_CURRENT_BINARY_DIR}/bad_set)
add_test(NAME cli.run_writes_summary_and_trajectory
         COMMAND sh ${EXPECT} 0 "" ${CMAKE_CURRENT_BINARY_DIR}/short_run/trajectory.csv
                 ${VINESIM} run ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --duration 2 --quiet
                 --out ${CMAKE_CURRENT_BINARY_DIR}/short_run)
add_test(NAME cli.render_one_frame
         COMMAND sh ${EXPECT} 0 "" ${CMAKE_CURRENT_BINARY_DIR}/frame.png ${VINESIM} render ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml
                 --at 0.2 --size 160x90 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/frame.png)
add_test(NAME cli.render_unknown_camera_is_bad_input
         COMMAND sh ${EXPECT} 2 "unknown camera 'nope'" "" ${VINESIM} render
                 ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --camera nope --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
add_test(NAME cli.render_huge_size_is_bad_input
         COMMAND sh ${EXPECT} 2 "8192" "" ${VINESIM} render
                 ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --size 9000x100 --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
add_test(NAME cli.render_zero_size_is_bad_input
         COMMAND sh ${EXPECT} 2 "error" "" ${VINESIM} render
                 ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --size 0x100 --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
add_test(NAME cli.render_unwritable_path_is_bad_input
         COMMAND sh ${EXPECT} 2 "cannot write" "" ${VINESIM} render
                 ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --out /proc/vinesim-no/x.png)
# Without ffmpeg on PATH, --video says what to install and still writes the frames.
add_test(NAME cli.render_video_without_ffmpeg
         COMMAND sh ${EXPECT} 2 "apt-get install ffmpeg"
                 ${CMAKE_CURRENT_BINARY_DIR}/frames/frame_00001.png
                 /usr/bin/env PATH=/nonexistent ${VINESIM} render ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --fps 5 --duration 0.2
                 --size 64x36 --quiet --video ${CMAKE_CURRENT_BINARY_DIR}/v.mp4 --out ${CMAKE_CURRENT_BINARY_DIR}/frames)
# vinesim bench (issue 18): hash as `run`'s, JSON valid against docs/bench_report.schema.json, plot, --compare.
add_test(NAME cli.bench_json_matches_schema
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bench_report.sh ${VINESIM} ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/bench ${PROJECT_SOURCE_DIR}/docs/bench_report.schema.json
                 ${PROJECT_SOURCE_DIR}/docs/outputs.md
                 ${PROJECT_SOURCE_DIR}/tests/sim/data/bench_a.json ${PROJECT_SOURCE_DIR}/tests/sim/data/bench_b.json)
add_test(NAME cli.bench_needs_scene_or_compare
         COMMAND sh ${EXPECT} 2 "bench:1:1: error: give either a scene or --compare" "" ${VINESIM} bench)
add_test(NAME cli.bench_compare_bad_file_is_bad_input
         COMMAND sh ${EXPECT} 2 "bench_not_json.json:3:" "" ${VINESIM} bench --compare
                 ${PROJECT_SOURCE_DIR}/tests/sim/data/bench_a.json ${PROJECT_SOURCE_DIR}/tests/sim/data/bench_not_json.json)
add_test(NAME cli.bench_unwritable_json_is_bad_input
         COMMAND sh ${EXPECT} 2 "cannot write" "" ${VINESIM} bench ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml
                 --duration 0.1 --json /proc/vinesim-no/report.json)
# Figures from one run (vinesim run --render, then render --run): the run
# keeps its states and draws its overview; panels, time-lapses and obstacle
# times are drawn from those states without a replay; mismatches are bad input.
set(RENDER_RUN ${CMAKE_CURRENT_BINARY_DIR}/render_run)
add_test(NAME cli.run_render_keeps_states_and_draws_overview
         COMMAND sh ${EXPECT} 0 "" ${RENDER_RUN}/overview.png
                 ${VINESIM} run ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --duration 1 --render --quiet --out ${RENDER_RUN})
set_tests_properties(cli.run_render_keeps_states_and_draws_overview PROPERTIES FIXTURES_SETUP render_states)
add_test(NAME cli.render_panel_from_run_states
         COMMAND sh ${EXPECT} 0 "" ${RENDER_RUN}/panel.png
                 ${VINESIM} render ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --run ${RENDER_RUN} --panel --size 160x90
                 --quiet --out ${RENDER_RUN}/panel.png)
add_test(NAME cli.render_timelapse_from_run_states
         COMMAND sh ${EXPECT} 0 "" ${RENDER_RUN}/timelapse.png
                 ${VINESIM} render ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --run ${RENDER_RUN} --timelapse --every 0.5
                 --size 160x90 --quiet --out ${RENDER_RUN}/timelapse.png)
add_test(NAME cli.render_unpassed_obstacle_is_bad_input
         COMMAND sh ${EXPECT} 2 "obstacle 'stairs' was not passed" "" ${VINESIM} render
                 ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --run ${RENDER_RUN} --at obstacle:stairs --out ${RENDER_RUN}/x.png)
add_test(NAME cli.render_states_of_another_scene_are_bad_input
         COMMAND sh ${EXPECT} 2 "render states are of scene 'robosoft2018'" "" ${VINESIM} render
                 ${PROJECT_SOURCE_DIR}/scenes/chavin_location2.yaml --run ${RENDER_RUN} --out ${RENDER_RUN}/x.png)
set_tests_properties(cli.render_panel_from_run_states cli.render_timelapse_from_run_states
                     cli.render_unpassed_obstacle_is_bad_input cli.render_states_of_another_scene_are_bad_input
                     PROPERTIES FIXTURES_REQUIRED render_states)
add_test(NAME cli.render_missing_states_are_bad_input
         COMMAND sh ${EXPECT} 2 "no render states here" "" ${VINESIM} render
                 ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --run ${CMAKE_CURRENT_BINARY_DIR}/no_such_run --out x.png)
add_test(NAME cli.render_unknown_obstacle_is_bad_input
         COMMAND sh ${EXPECT} 2 "unknown obstacle 'nope'" "" ${VINESIM} render
                 ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --at obstacle:nope --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
add_test(NAME cli.render_bad_cutaway_is_bad_input
         COMMAND sh ${EXPECT} 2 "--cutaway:1:1: error" "" ${VINESIM} render
                 ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml --cutaway sideways --out ${CMAKE_CURRENT_BINARY_DIR}/x.png)
add_test(NAME cli.render_cutaway_frame
         COMMAND sh ${EXPECT} 0 "" ${CMAKE_CURRENT_BINARY_DIR}/cutaway.png ${VINESIM} render
                 ${PROJECT_SOURCE_DIR}/scenes/chavin_location2.yaml --camera plan --cutaway translucent:0.3 --at 0.1
                 --size 160x90 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cutaway.png)
