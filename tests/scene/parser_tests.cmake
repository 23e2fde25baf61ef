centric_test(scene_parser_tests ${CMAKE_CURRENT_LIST_DIR}/scene_parser_test.cpp)
target_link_libraries(scene_parser_tests PRIVATE GTest::gmock)
# The test parses every scenes/*.yaml of the source tree.
target_compile_definitions(scene_parser_tests PRIVATE CENTRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Bad input: include cycles and depth, devices and oversized files (bounded in time).
centric_test(scene_bad_input_tests ${CMAKE_CURRENT_LIST_DIR}/bad_input_test.cpp)
target_link_libraries(scene_bad_input_tests PRIVATE GTest::gmock)
