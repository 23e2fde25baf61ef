# Bad input as a user gives it to the command: refused at its key with exit code 2, fast (the
# TIMEOUT catches a hang).
set(bad_input_dir ${CMAKE_CURRENT_SOURCE_DIR}/bad_input)
# bad_input_test(<name> <exit code> <stderr regex> <command args...>)
function(bad_input_test name code err)
  add_test(NAME app.${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECT_CODE=${code} "-DEXPECT_ERR=${err}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.cmake -- $<TARGET_FILE:centric_cli> ${ARGN})
  set_tests_properties(app.${name} PROPERTIES TIMEOUT 10)
endfunction()

bad_input_test(cli_check_self_task 2
  "self_task.yaml:3:12: error: task_file 'self_task.yaml' makes a cycle: self_task.yaml -> self_task.yaml"
  check ${bad_input_dir}/self_task.yaml)
bad_input_test(cli_check_urdf_dev_zero 2
  "urdf_dev_zero.yaml:3:21: error: 'urdf' of robot 'r': '/dev/zero' is a character device, not a regular file"
  check ${bad_input_dir}/urdf_dev_zero.yaml)
bad_input_test(cli_run_task_dev_zero 2
  "task_dev_zero.yaml:3:12: error: task_file '/dev/zero': cannot read scene file: a character device, not a regular file"
  run ${bad_input_dir}/task_dev_zero.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/cli_task_dev_zero)
bad_input_test(cli_run_wait_forever 2
  "wait_forever.yaml:4:11: error: 'wait' at task\\[0\\] must be in \\[0, 86400\\] s \\(a day of control time\\), got 1e300"
  run ${bad_input_dir}/wait_forever.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/cli_wait_forever)
bad_input_test(cli_run_obstacle_in_box 1
  "obstacle_in_box.yaml:[0-9]+:5: timeline obstacle 'post' \\(add_obstacle at 0.3 s\\) would be [0-9.]+ mm deep inside box1 at 0.300 s \\(touching is up to 0.1 mm\\): the task was cancelled, at rest at"
  run ${bad_input_dir}/obstacle_in_box.yaml --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_obstacle_in_box)
bad_input_test(cli_run_rate_too_high 2 "centric: --rate must be in \\[10, 10000\\] Hz, got 1e\\+09"
  run ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml --rate 1e9 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_rate_too_high)

# What the command says about failed, cancelled and robotless steps (run_scene in-process).
centric_app_test(app_bad_input_tests ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_run_test.cpp)
target_link_libraries(app_bad_input_tests PRIVATE GTest::gmock)
target_compile_definitions(app_bad_input_tests PRIVATE CENTRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
bad_input_test(cli_run_max_sim_time 1
  "centric: task failed: the task ran longer than --max-sim-time 0.5 s of control time: cancelled at 0.501 s"
  run ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml --max-sim-time 0.5 --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/cli_max_sim_time)
bad_input_test(cli_run_max_sim_time_zero 2 "--max-sim-time: must be a number > 0 s, at most 10\\^12, got 0"
  run ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml --max-sim-time 0 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_max_sim_time_zero)

# Ctrl-C and SIGTERM at a random moment of a run paced at wall time (the stacking task, about
# 6 s): the robots stopped within their limits, the outputs written, exit code 130.
foreach(sig INT TERM)
  add_test(NAME app.cli_run_interrupted_${sig}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_run.sh $<TARGET_FILE:centric_cli>
                   ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_interrupted_${sig} ${sig})
  set_tests_properties(app.cli_run_interrupted_${sig} PROPERTIES TIMEOUT 30)
endforeach()

# SIGTERM while the first motion is planned by a search that cannot succeed (box1 held in a
# cage it cannot leave, `planning_time: 60`): the cancel ends the search, exit code 130 within 2 s.
add_test(NAME app.cli_run_interrupted_search
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt_search.sh $<TARGET_FILE:centric_cli>
                 ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/caged_search.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_interrupted_search)
set_tests_properties(app.cli_run_interrupted_search PROPERTIES TIMEOUT 30)

# A disk that fills while the outputs are written (files limited to 1 MiB; the stacking run's
# trace.csv of every cycle is about 2.5 MB, written as the task runs): exit code 3 naming the
# file, nothing half-written left.
add_test(NAME app.cli_run_full_disk
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_run.sh $<TARGET_FILE:centric_cli>
                 ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_full_disk)
set_tests_properties(app.cli_run_full_disk PROPERTIES TIMEOUT 30)
# Options whose values would overflow a counter are bounded (a settle of 1e300 s ended the
# program with an uncaught error).
bad_input_test(cli_run_physics_settle_too_long 2 "--physics-settle: must be a number from 0 to 86400 s, got 1e300"
  run ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml --physics --physics-settle 1e300 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_settle)
bad_input_test(cli_run_replay_hz_too_low 2 "--replay-hz: must be a number from 0.1 to 1000, got 1e-300"
  run ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml --replay-hz 1e-300 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_replay_hz)
# NaN passed every range check (each comparison with it is false): refused like any other value.
bad_input_test(cli_run_max_sim_time_nan 2 "--max-sim-time: must be a number > 0 s, at most 10\\^12, got nan"
  run ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml --max-sim-time nan --out ${CMAKE_CURRENT_BINARY_DIR}/cli_max_sim_time_nan)
bad_input_test(cli_run_replay_hz_nan 2 "--replay-hz: must be a number from 0.1 to 1000, got nan"
  run ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml --replay-hz nan --out ${CMAKE_CURRENT_BINARY_DIR}/cli_replay_hz_nan)
bad_input_test(cli_run_physics_settle_nan 2 "--physics-settle: must be a number from 0 to 86400 s, got nan"
  run ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml --physics --physics-settle nan --out ${CMAKE_CURRENT_BINARY_DIR}/cli_settle_nan)
bad_input_test(cli_run_trace_every_zero 2 "--trace-every: Value 0 not in range 1 to 1000000000"
  run ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml --trace-every 0 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_trace_every_zero)
# A timeline that removes an obstacle of the scene (before: the recorder read its removed frame
# and the run aborted).
bad_input_test(cli_run_timeline_removes_a_scene_obstacle 0 ".*"
  run ${bad_input_dir}/remove_scene_obstacle.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/cli_remove_scene_obstacle)
