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

# Bad input the loaders refuse, each with its exact diagnostic and exit code 2
# (docs/file-formats.md). An expected stderr line starting with '=' is exact.
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(COURSE ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml)
set(OUT ${CMAKE_CURRENT_BINARY_DIR}/bad)
foreach(case nan_vertex inf_vertex scale_overflow degenerate empty)
  set(mesh_scene ${DATA}/mesh_${case}.yaml)
  set(mesh_line_nan_vertex "obstacle 'rock': mesh has a vertex that is not finite: (nan, 0, 0) in '${DATA}/nan_vertex.obj'")
  set(mesh_line_inf_vertex "obstacle 'rock': mesh has a vertex that is not finite: (0, inf, 0) in '${DATA}/inf_vertex.obj'")
  set(mesh_line_scale_overflow
      "obstacle 'rock': mesh has a vertex that is not finite after scaling by 1e+308: (0, 10, 0) in '${DATA}/tetra.obj'")
  set(mesh_line_degenerate "obstacle 'rock': mesh has no triangles: '${DATA}/degenerate_triangles.obj'")
  # A file without faces is refused by assimp itself, in its words.
  set(mesh_line_empty "obstacle 'rock': cannot read mesh: Validation failed: Mesh  contains no faces")
  add_test(NAME cli.mesh_${case}_is_bad_input
           COMMAND sh ${EXPECT} 2 "=${mesh_scene}:14:11: error: ${mesh_line_${case}}" ""
                   ${VINESIM} run ${mesh_scene} --quiet --out ${OUT})
endforeach()
add_test(NAME cli.link_count_bound_is_bad_input
         COMMAND sh ${EXPECT} 2 "=--set:1:37: error: robot discretisation: link_length 1e-06 m over length_max 7.5 m gives 7.5e+06 links, more than the limit of 2000 (link_length >= 0.00375 m for this body)" ""
                 ${VINESIM} run ${PROJECT_SOURCE_DIR}/scenes/chavin_location3.yaml
                 --set robot.discretisation.link_length_mm=0.001 --duration 1 --quiet --out ${OUT})
add_test(NAME cli.link_count_bound_names_the_body_length
         COMMAND sh ${EXPECT} 2 "=--set:1:25: error: robot discretisation: link_length 0.025 m over length_max 1000 m gives 40000 links, more than the limit of 2000 (link_length >= 0.5 m for this body)" ""
                 ${VINESIM} run ${COURSE} --set robot.body.length_max_m=1000 --duration 1 --quiet --out ${OUT})
foreach(d 0 -5 nan inf)
  foreach(cmd run render)
    add_test(NAME cli.${cmd}_duration_${d}_is_bad_input
             COMMAND sh ${EXPECT} 2 "=--duration:1:1: error: duration must be a positive, finite number of seconds, got ${d}" ""
                     ${VINESIM} ${cmd} ${COURSE} --duration ${d} --quiet --out ${OUT}/d.png)
  endforeach()
endforeach()
add_test(NAME cli.obstacle_enclosing_the_base_is_bad_input
         COMMAND sh ${EXPECT} 2 "=${DATA}/base_inside_obstacle.yaml:13:11: error: obstacle 'crate' overlaps the robot's start: the robot's first 0.1 m of body (radius 0.025 m) out of the base starts inside it" ""
                 ${VINESIM} run ${DATA}/base_inside_obstacle.yaml --quiet --out ${OUT})
add_test(NAME cli.obstacle_overlapping_the_base_is_bad_input
         COMMAND sh ${EXPECT} 2 "=${DATA}/base_overlaps_obstacle.yaml:13:11: error: obstacle 'post' overlaps the robot's start: the robot's first 0.1 m of body (radius 0.025 m) out of the base comes within 0.010026 m of it; at least 0.0125 m needed" ""
                 ${VINESIM} run ${DATA}/base_overlaps_obstacle.yaml --quiet --out ${OUT})
# The same post 3 cm farther out only touches the tube: accepted.
add_test(NAME cli.obstacle_beside_the_base_is_accepted
         COMMAND sh ${EXPECT} 0 "" "" ${VINESIM} validate ${DATA}/base_touches_obstacle.yaml)
add_test(NAME cli.base_in_the_ground_is_bad_input
         COMMAND sh ${EXPECT} 2 "=${COURSE}:44:5: error: robot base: the robot's first 0.1 m of body (radius 0.025 m) out of the base starts below the ground (its axis 0.1 m under it; at least 0.0125 m above it needed)" ""
                 ${VINESIM} run ${COURSE} --set robot.base.position_m.2=-0.1 --quiet --out ${OUT})
add_test(NAME cli.teleop_keyframes_out_of_order_is_bad_input
         COMMAND sh ${EXPECT} 2 "=${DATA}/teleop_out_of_order.yaml:7:5: error: keyframe 3: t_s 3 must be later than the previous keyframe's 5" ""
                 ${VINESIM} run ${COURSE} --teleop ${DATA}/teleop_out_of_order.yaml --quiet --out ${OUT})

# Exit code 3 (SPEC): a run that blows up (gravity 10^4 g: the tip leaves at
# over 100 m/s within 3 ms; logged every step) and one whose base-station
# integration fails (a motor of no inertia: CVODE's corrector stops
# converging at t = 0.08 s) both keep their outputs up to the last finite
# state and say why in summary.json.
add_test(NAME cli.blow_up_exits_3_and_keeps_outputs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/diverged_run.sh ${VINESIM} ${CMAKE_CURRENT_BINARY_DIR}/blow_up
                 "the tip moved at" ${COURSE} --set gravity_mps2.2=-1e5 --set log_rate_hz=1000 --duration 1)
add_test(NAME cli.cvode_failure_exits_3_and_keeps_outputs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/diverged_run.sh ${VINESIM} ${CMAKE_CURRENT_BINARY_DIR}/cvode_failure
                 "CVODE: CVode failed with CV_CONV_FAILURE" ${COURSE}
                 --set robot.base_station.motor.inertia_kgm2=1e-300 --duration 1)

# Kill safety (docs/outputs.md, "When a command is stopped"): SIGKILL at a
# random time leaves whole files; SIGTERM and SIGINT mark them incomplete.
add_test(NAME cli.run_kill_safety
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/kill_safety.sh ${VINESIM} run ${CMAKE_CURRENT_BINARY_DIR}/kill_run
                 ${COURSE} --duration 100 --quiet)
add_test(NAME cli.render_kill_safety
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/kill_safety.sh ${VINESIM} render ${CMAKE_CURRENT_BINARY_DIR}/kill_render
                 ${COURSE} --fps 10 --duration 100 --size 64x36 --quiet)
set_tests_properties(cli.run_kill_safety cli.render_kill_safety PROPERTIES TIMEOUT 120)

# Measured inputs and vinesim fit (docs/file-formats.md 5a, 5b).
set(PLAIN_TUBE ${PROJECT_SOURCE_DIR}/examples/plain_tube)
add_test(NAME cli.run_inputs_writes_trajectory
         COMMAND sh ${EXPECT} 0 "" ${CMAKE_CURRENT_BINARY_DIR}/inputs_run/trajectory.csv
                 ${VINESIM} run ${PLAIN_TUBE}/floor.yaml --inputs ${CMAKE_CURRENT_SOURCE_DIR}/data/inputs_short.csv
                 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/inputs_run)
add_test(NAME cli.run_inputs_nan_is_bad_input
         COMMAND sh ${EXPECT} 2 "=${CMAKE_CURRENT_SOURCE_DIR}/data/inputs_nan.csv:3:5: error: expected a finite number, got 'nan'" ""
                 ${VINESIM} run ${PLAIN_TUBE}/floor.yaml --inputs ${CMAKE_CURRENT_SOURCE_DIR}/data/inputs_nan.csv
                 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/inputs_nan)
add_test(NAME cli.run_inputs_voltage_beyond_supply_is_bad_input
         COMMAND sh ${EXPECT} 2 "inputs_over_supply.csv:3:16: error: motor_u_v: 40 V is beyond the motor supply" ""
                 ${VINESIM} run ${PLAIN_TUBE}/floor.yaml --inputs ${CMAKE_CURRENT_SOURCE_DIR}/data/inputs_over_supply.csv
                 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/inputs_over)
add_test(NAME cli.fit_unknown_parameter_path_is_bad_input
         COMMAND sh ${EXPECT} 2 "fit_bad_path.yaml:7:.*stiction_nm" ""
                 ${VINESIM} fit ${CMAKE_CURRENT_SOURCE_DIR}/data/fit_bad_path.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/fit_bad)
add_test(NAME cli.fit_writes_its_outputs
         COMMAND sh ${EXPECT} 0 "fit: iteration" ${CMAKE_CURRENT_BINARY_DIR}/fit_short/fit.json
                 ${VINESIM} fit ${CMAKE_CURRENT_SOURCE_DIR}/data/fit_short.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/fit_short)
add_test(NAME cli.validate_fit_and_measured_log
         COMMAND sh ${EXPECT} 0 "" "" ${VINESIM} validate ${PLAIN_TUBE}/fit.yaml ${PLAIN_TUBE}/logs/held_out.csv
                 ${PLAIN_TUBE}/plain_tube.yaml ${PLAIN_TUBE}/floor.yaml)
add_test(NAME cli.run_inputs_pressure_of_an_absent_actuator_is_bad_input
         COMMAND sh ${EXPECT} 2 "inputs_absent_actuator.csv:1:16: error: p_act1_kpa: the robot has 0 actuators" ""
                 ${VINESIM} run ${PLAIN_TUBE}/floor.yaml --inputs ${CMAKE_CURRENT_SOURCE_DIR}/data/inputs_absent_actuator.csv
                 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/inputs_absent)
