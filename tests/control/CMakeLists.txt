centric_test(control_tests execution_test.cpp stop_ramp_test.cpp sim_control_test.cpp sim_control_stop_test.cpp
             sim_control_device_test.cpp sim_control_fault_test.cpp sim_control_timing_test.cpp
             sim_control_splice_test.cpp)

# PhysicsControl: MuJoCo behind the control, on the scenes of scenes/.
centric_test(physics_tests physics_control_test.cpp)
target_link_libraries(physics_tests PRIVATE centric::physics)
target_compile_definitions(physics_tests PRIVATE CENTRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# InverseDynamics against mj_inverse on the model PhysicsControl writes (an internal header).
centric_test(physics_dynamics_tests physics_dynamics_test.cpp)
target_link_libraries(physics_dynamics_tests PRIVATE centric::physics mujoco::mujoco)
target_include_directories(physics_dynamics_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
