centric_test(collision_tests ${CMAKE_CURRENT_SOURCE_DIR}/collision_world_test.cpp)
centric_test(planning_tests ${CMAKE_CURRENT_SOURCE_DIR}/path_planning_test.cpp)
