add_library(centric
  math/pose.cpp
  world/clock.cpp
  world/closest_name.cpp
  world/geometry.cpp
  world/mass_properties.cpp
  world/mesh_cache.cpp
  world/mesh_mass.cpp
  world/triangle_mesh.cpp
  world/bounded_io_system.cpp
  world/object_description.cpp
  world/physical_object.cpp
  world/workpiece.cpp
  world/grip_sites.cpp
  world/mesh_grips.cpp
  world/grip_frame_check.cpp
  world/world.cpp
  world/frame_graph.cpp
  world/frame_graph_dump.cpp
  world/pose_samples.cpp
  robot/analytic_ik.cpp
  robot/opw_ik.cpp
  robot/ur_ik.cpp
  robot/gripper.cpp
  robot/inverse_kinematics.cpp
  robot/kinematics.cpp
  robot/inverse_dynamics.cpp
  robot/link_mass.cpp
  robot/model_file.cpp
  robot/limit_defaults.cpp
  robot/payload_estimate.cpp
  robot/carrying_capacity.cpp
  robot/ik_solver.cpp
  robot/reach.cpp
  robot/resource_path.cpp
  robot/robot.cpp
  robot/robot_model.cpp
  robot/urdf_import.cpp
  robot/urdf_joint_tree.cpp
  robot/urdf_shape_line.cpp
  robot/urdf_values.cpp
  robot/urdf_xml_check.cpp
  motion/axis_profile.cpp
  motion/joint_trajectory.cpp
  motion/moving_profile.cpp
  motion/axis_brake.cpp
  motion/to_rest_planner.cpp
  motion/stop_profiles.cpp
  motion/sampled_trajectory.cpp
  motion/trajectory.cpp
  motion/torque_scaling.cpp
  motion/cartesian_error.cpp
  motion/cartesian_limits.cpp
  motion/cartesian_path.cpp
  motion/cartesian_motion.cpp
  motion/lin.cpp
  motion/circ.cpp
  motion/blend.cpp
  motion/time_shift.cpp
  motion/waypoint_motion.cpp
  motion/synchronize.cpp
  control/control_messages.cpp
  control/cycle_statistics.cpp
  control/deadline_pacer.cpp
  control/execution.cpp
  control/sim_control.cpp
  control/sim_control_cycle.cpp
  control/sim_control_splice.cpp
  control/robot_control.cpp
  control/stop_ramp.cpp
  command/cell.cpp
  command/command.cpp
  command/command_history.cpp
  command/command_reporter.cpp
  command/commandable_object.cpp
  command/delegation.cpp
  command/delegation_strategy.cpp
  command/delegation_trace.cpp
  command/device_commands.cpp
  command/gripper_strategy.cpp
  command/release_contact.cpp
  command/hand_over.cpp
  command/load_sharing_strategy.cpp
  command/drive_limits.cpp
  command/guarded_submit.cpp
  command/line_detour.cpp
  command/motion_guard.cpp
  command/motion_monitor.cpp
  command/macro_commands.cpp
  command/motion_command.cpp
  command/object_command.cpp
  command/processing_strategy.cpp
  command/resting_strategy.cpp
  command/shared_hold.cpp
  command/robot_in_the_way.cpp
  command/robot_strategy.cpp
  command/robot_motion_plan.cpp
  command/robot_hand_over.cpp
  command/wait_for_motion_before.cpp
  command/transformation.cpp
  scene/robot_model_loader.cpp
  scene/build_order.cpp
  scene/scene_cell.cpp
  scene/scene_error.cpp
  scene/scene_names.cpp
  scene/scene_object_readers.cpp
  scene/scene_grip_reader.cpp
  scene/scene_parser.cpp
  scene/scene_loader.cpp
  scene/scene_files.cpp
  scene/scene_pose_reader.cpp
  scene/scene_robot_readers.cpp
  scene/task_reader.cpp
  scene/yaml_document.cpp
  scene/yaml_reader.cpp
  scene/scene_task.cpp
  scene/scene_timeline.cpp
  scene/scene_timeline_overlap.cpp
  scene/static_object.cpp
  scene/mesh_shape_check.cpp
  task/manipulator.cpp
  task/pick_lines.cpp
  task/pick_steps.cpp
  task/pick_strategy.cpp
  task/selection.cpp
  task/service_directory.cpp
  task/grip_order.cpp
  planning/collision_shape.cpp
  planning/convex_hull.cpp
  planning/collision_world.cpp
  planning/motion_bounds.cpp
  planning/edge_check.cpp
  planning/joint_path_planner.cpp
  planning/primitive_distance.cpp
  planning/collision_policy.cpp
  planning/trajectory_check.cpp
  planning/plan_around.cpp
  planning/free_configuration.cpp
)
add_library(centric::centric ALIAS centric)
target_include_directories(centric PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(centric PUBLIC cxx_std_20)
target_link_libraries(centric PUBLIC Eigen3::Eigen Threads::Threads
  PRIVATE yaml-cpp ${urdfdom_LIBRARIES} tinyxml2::tinyxml2 fcl ${OMPL_LIBRARY} assimp::assimp Qhull::qhull_r
  $<BUILD_INTERFACE:centric_warnings>)
target_include_directories(centric SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS} ${OMPL_INCLUDE_DIR})
# Private headers shared by several modules ("internal/concat.hpp").
target_include_directories(centric PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Built-in robot models: the installed copy first, else the source tree's.
target_compile_definitions(centric PRIVATE
  CENTRIC_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models"
  CENTRIC_INSTALLED_MODELS_DIR="${CMAKE_INSTALL_FULL_DATADIR}/centric/models")
set_target_properties(centric PROPERTIES POSITION_INDEPENDENT_CODE ON)

# PhysicsControl: MuJoCo as the plant behind SimControl. A library of its own, so that what does
# not simulate physics does not link MuJoCo.
add_library(centric_physics
  control/physics/physics_model.cpp
  control/physics/resting_mesh.cpp
  control/physics/physics_plant.cpp
  control/physics/physics_control.cpp
  control/physics/physics_drives.cpp
  scene/physics_factory.cpp
)
add_library(centric::physics ALIAS centric_physics)
target_link_libraries(centric_physics PUBLIC centric PRIVATE mujoco::mujoco $<BUILD_INTERFACE:centric_warnings>)
target_include_directories(centric_physics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The control over the network (centric_dds): only where Cyclone DDS and its idlc are installed.
find_package(CycloneDDS QUIET)
if(CycloneDDS_FOUND)
  add_subdirectory(dds)
else()
  message(STATUS "Cyclone DDS not found: centric_dds, `centric serve` and `--control dds` are not built")
endif()

# Robot programs out (centric_export): text only, a library of its own for `centric export`.
add_subdirectory(export)
