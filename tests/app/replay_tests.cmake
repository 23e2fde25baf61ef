# replay.html: the writer's unit tests, and a headless-browser check that the page draws the
# synthetic run (write_synthetic_replay writes it, browser/check_replay.sh opens it).
centric_app_test(replay_html_test ${CMAKE_CURRENT_SOURCE_DIR}/replay_html_test.cpp)

add_executable(write_synthetic_replay ${CMAKE_CURRENT_SOURCE_DIR}/browser/write_synthetic_replay.cpp)
target_link_libraries(write_synthetic_replay PRIVATE centric_app centric_warnings)
target_include_directories(write_synthetic_replay PRIVATE ${PROJECT_SOURCE_DIR}/tests)
set_target_properties(write_synthetic_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")

set(replay_browser_dir ${PROJECT_BINARY_DIR}/tests/replay_browser)
add_test(NAME app.replay_browser.write
  COMMAND write_synthetic_replay ${replay_browser_dir}/replay.html)
set_tests_properties(app.replay_browser.write PROPERTIES FIXTURES_SETUP replay_browser_page)

# Expected bodies: kSyntheticBodies in browser/synthetic_recording.hpp.
add_test(NAME app.replay_browser
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/browser/check_replay.sh ${replay_browser_dir}/replay.html 10)
set_tests_properties(app.replay_browser PROPERTIES
  FIXTURES_REQUIRED replay_browser_page SKIP_RETURN_CODE 77 TIMEOUT 300)
