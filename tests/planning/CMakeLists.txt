centric_test(collision_tests ${CMAKE_CURRENT_SOURCE_DIR}/collision_world_test.cpp)
