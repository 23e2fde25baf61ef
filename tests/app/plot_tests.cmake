# trace.csv and joints.svg writers, and the recording's storage for long runs.
centric_app_test(app_output_tests
  ${CMAKE_CURRENT_SOURCE_DIR}/trace_csv_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/recording_storage_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/joints_svg_test.cpp)
