centric_test(collision_tests ${CMAKE_CURRENT_SOURCE_DIR}/collision_world_test.cpp)
centric_test(planning_tests ${CMAKE_CURRENT_SOURCE_DIR}/path_planning_test.cpp)
centric_test(primitive_distance_tests ${CMAKE_CURRENT_SOURCE_DIR}/primitive_distance_test.cpp)
target_link_libraries(primitive_distance_tests PRIVATE fcl)  # the reference the closed forms are held to
centric_test(free_motion_tests ${CMAKE_CURRENT_SOURCE_DIR}/free_motion_test.cpp)
centric_test(mesh_collision_tests ${CMAKE_CURRENT_SOURCE_DIR}/mesh_collision_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh_robot_test.cpp)
# FCL's own results are the reference; the hull is internal to src/planning.
target_link_libraries(mesh_collision_tests PRIVATE fcl)
target_include_directories(mesh_collision_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/planning)
centric_test(mesh_piece_collision_tests ${CMAKE_CURRENT_SOURCE_DIR}/mesh_piece_collision_test.cpp)
target_compile_definitions(mesh_piece_collision_tests PRIVATE CENTRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
