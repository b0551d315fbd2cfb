# Scene-level validation tests of issue 5: whole runs of the shipped scenes
# and scripts, through the Scenario class (gtest) or the vinesim executable
# (add_test). Each test is one run (or one pair of runs), never tuned per test.
# The claims of the paper that the twin does not reproduce yet are not here;
# they are listed, with measured numbers, in the issue-5 report.
vinesim_add_test(test_scenario sand_test.cpp)
target_link_libraries(test_scenario PRIVATE vine_sim vine_scenes)
target_compile_definitions(test_scenario PRIVATE VINESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

set(VINESIM $<TARGET_FILE:vinesim>)
set(EXPECT ${PROJECT_SOURCE_DIR}/tests/cli/expect_exit.sh)
set(COURSE ${PROJECT_SOURCE_DIR}/scenes/robosoft2018.yaml)
set(DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(OUT ${CMAKE_CURRENT_BINARY_DIR})

# Determinism: a repeated run and the replay of its --record log end with the
# same state_hash. 4 s of the course with the aim_aperture keyframe moved to
# t = 1 s, so that the aiming operator moves the joystick from the tip the
# twin shows and the log carries those non-trivial quaternions.
add_test(NAME scenario.determinism_repeat_and_recorded_log_replay
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/replay_same_hash.sh ${VINESIM} ${COURSE} 4 ${OUT}/determinism
                 --set teleop.keyframes.aim_aperture.t_s=1)

# Bad input through the CLI: exit code 2 and one file:line:col diagnostic.
add_test(NAME scenario.bad_input.missing_scene
         COMMAND sh ${EXPECT} 2 "no-such-scene.yaml:1:1: error: cannot open file" ""
                 ${VINESIM} run no-such-scene.yaml --quiet --out ${OUT}/bad)
add_test(NAME scenario.bad_input.unknown_set_path
         COMMAND sh ${EXPECT} 2 "--set:2:1: error: scene: unknown key 'no'" ""
                 ${VINESIM} run ${COURSE} --set duration_s=5 --set no.such.path=1 --quiet --out ${OUT}/bad)
add_test(NAME scenario.bad_input.set_value_out_of_range
         COMMAND sh ${EXPECT} 2 "--set:1:28: error: obstacle 'aperture': 'side_cm' must be > 0 cm" ""
                 ${VINESIM} run ${COURSE} --set obstacles.aperture.side_cm=-1 --quiet --out ${OUT}/bad)
add_test(NAME scenario.bad_input.teleop_unknown_key
         COMMAND sh ${EXPECT} 2 "bad_teleop_unknown_key.yaml:6:22: error: keyframe 1: unknown key 'presure'" ""
                 ${VINESIM} run ${COURSE} --teleop ${DATA}/bad_teleop_unknown_key.yaml --quiet --out ${OUT}/bad)
add_test(NAME scenario.bad_input.teleop_log_out_of_range
         COMMAND sh ${EXPECT} 2 "bad_log_range.csv:4:6: error: r_p: must be in \\[0, 1023\\]" ""
                 ${VINESIM} run ${COURSE} --teleop ${DATA}/bad_log_range.csv --quiet --out ${OUT}/bad)
add_test(NAME scenario.bad_input.teleop_missing
         COMMAND sh ${EXPECT} 2 "no-such-script.yaml:1:1: error: cannot open file" ""
                 ${VINESIM} run ${COURSE} --teleop ${DATA}/no-such-script.yaml --quiet --out ${OUT}/bad)

# Chavin de Huantar (issue 5): one run of each shipped scene with its shipped
# operator script, claims of the paper ("Deployment at an Archaeological
# Site") checked on summary.json / trajectory.csv by scene_check.sh, which
# prints each measured value with its threshold. The thresholds sit below the
# paper's approximate lengths (about 6 m, 5 m and 3 m grown) because the paper
# gives them as approximate. Each run is long (about 1.5-3.5 min wall on 2
# shared cores), hence LABELS long.
set(SCENE_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/scene_check.sh)
set(CHAVIN_SCENES ${PROJECT_SOURCE_DIR}/scenes)
# L1: past the rock blockage, grown at least 5.5 m (paper: about 6 m).
add_test(NAME scenario.chavin_l1_past_blockage
         COMMAND sh ${SCENE_CHECK} ${VINESIM} ${CHAVIN_SCENES}/chavin_location1.yaml 100 ${OUT}/chavin_l1
                 "passed:rock_fill >= 1" "grown_length_m >= 5.5")
# L2: the tip crosses the duct's gate 0.5 m into the leg after the 90-degree
# right-hand turn, grown at least 4.5 m (paper: about 5 m).
add_test(NAME scenario.chavin_l2_passes_turn
         COMMAND sh ${SCENE_CHECK} ${VINESIM} ${CHAVIN_SCENES}/chavin_location2.yaml 92 ${OUT}/chavin_l2
                 "passed:duct >= 1" "grown_length_m >= 4.5")
# L3: the tip rises at least 1 m inside the vertical shaft: the shaft starts at
# centre-line height 0.175 + 1.2 sin 30 deg = 0.775 m, so tip z >= 1.775 m, and
# the tip is within the shaft's 30 x 30 cm footprint (x 1.54-1.84 m, |y| < 0.15 m).
add_test(NAME scenario.chavin_l3_rises_in_shaft
         COMMAND sh ${SCENE_CHECK} ${VINESIM} ${CHAVIN_SCENES}/chavin_location3.yaml 90 ${OUT}/chavin_l3
                 "tip_z >= 1.775" "tip_x >= 1.54" "tip_x <= 1.84" "tip_y >= -0.15" "tip_y <= 0.15")
# Retraction after L2: with the motor run in the retraction direction the body
# buckles instead of inverting (paper, challenges). The script stops growing at
# t = 78 s, switches to retract at 80 s and has the slider at half speed from
# 82 s to 92 s. Claims: summary buckled is true; from 82 s on the run is in the
# buckled state (at least 90 % of the rows: the state may flicker at onset);
# and the body gives back less than 0.1 m of length in those 10 s (inverting at
# half speed, ~5 cm/s, would take back ~0.5 m), with the spool stalled.
add_test(NAME scenario.chavin_l2_retraction_buckles
         COMMAND sh ${SCENE_CHECK} ${VINESIM} ${CHAVIN_SCENES}/chavin_location2.yaml 94 ${OUT}/chavin_l2_retract
                 "buckled >= 1" "buckled_fraction_after:82 >= 0.9" "length_lost_after:82 < 0.1"
                 "stalled_fraction_after:82 >= 0.9"
                 -- --teleop ${CHAVIN_SCENES}/teleop/chavin_location2_retract.yaml)
set_tests_properties(scenario.chavin_l1_past_blockage scenario.chavin_l2_passes_turn
                     scenario.chavin_l3_rises_in_shaft scenario.chavin_l2_retraction_buckles
                     PROPERTIES TIMEOUT 600 LABELS long COST 300)

# The RoboSoft 2018 course with the shipped operator (paper, "Soft Robot
# Navigation Competition"): all four obstacles passed, the goal (9.5 m) reached
# in under 180 s of simulated time (practice runs: under three minutes), no
# cylinder knocked over and at least one displaced (one was always slid out of
# the way). One run, 13-19 min of CPU on a 2-core CI machine (0.13x real time; the speed issue).
add_test(NAME scenario.robosoft_course_shipped_script
         COMMAND sh ${SCENE_CHECK} ${VINESIM} ${COURSE} 180 ${OUT}/robosoft
                 "goal_reached >= 1" "sim_time_s < 180" "passed:sand_pit >= 1" "passed:aperture >= 1"
                 "passed:stairs >= 1" "passed:cylinders >= 1" "knocked_over:cylinders <= 0"
                 "displaced:cylinders >= 1")
# COST: ctest starts the longest tests first in a parallel run (a fresh build has no timing history), so that
# they overlap with the short ones. The timeout leaves room above the 770 s measured on a fresh CI machine.
set_tests_properties(scenario.robosoft_course_shipped_script PROPERTIES TIMEOUT 1500 LABELS long COST 1000)
