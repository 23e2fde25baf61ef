# The control over the network (label dds): DdsControl, ControllerHost and `centric serve` on
# loopback, each test on a DDS domain of its own (61-79, 100-119; bench/dds 90) so parallel
# tests do not hear each other.
set(CENTRIC_DDS_LOOPBACK
  "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>")

add_executable(dds_tests dds_control_test.cpp controller_host_test.cpp joint_state_order_test.cpp transforms_test.cpp)
target_link_libraries(dds_tests PRIVATE centric::dds centric_dds_msgs GTest::gtest GTest::gtest_main centric_warnings)
target_include_directories(dds_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(dds_tests PRIVATE CENTRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(dds_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
gtest_discover_tests(dds_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS dds ENVIRONMENT "CYCLONEDDS_URI=${CENTRIC_DDS_LOOPBACK}" TIMEOUT 60)

# The two commands as processes: the stacking scene remote as local, a killed controller, a
# killed commander, remote as local with the controller under physics (domains 71-74). Named app.* as the command's other tests: sanitizer runs
# that do not build the command leave them out.
if(TARGET centric_cli)
  set(mode_domain_same 71)
  set(mode_domain_killed 72)
  set(mode_domain_silent 73)
  set(mode_domain_physics 74)
  foreach(mode same killed silent physics)
    add_test(NAME app.dds_stacking_${mode}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_and_run.sh $<TARGET_FILE:centric_cli>
                     ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml ${mode_domain_${mode}}
                     ${CMAKE_CURRENT_BINARY_DIR}/cli_stacking_${mode} ${mode})
    set_tests_properties(app.dds_stacking_${mode} PROPERTIES
      LABELS dds ENVIRONMENT "CYCLONEDDS_URI=${CENTRIC_DDS_LOOPBACK}" TIMEOUT 60)
  endforeach()

  # Every other shipped scene remote as local (domains 100-113). Paced at wall time on both
  # sides, each takes its control time (5 s to 2 min for palletizing): label wall_time, which the
  # sanitizer stage of CI leaves out (the stacking tests above run the same code there).
  set(domain 100)
  foreach(scene cans crossing load_sharing mesh_fixture mesh_part obstacle own_arm palletizing runtime_obstacle
          variations/base variations/moved variations/resized variations/heavy variations/two-robots)
    string(REPLACE "/" "_" name ${scene})
    add_test(NAME app.dds_${name}_same
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_and_run.sh $<TARGET_FILE:centric_cli>
                     ${PROJECT_SOURCE_DIR}/scenes/${scene}.yaml ${domain} ${CMAKE_CURRENT_BINARY_DIR}/cli_${name} same)
    set_tests_properties(app.dds_${name}_same PROPERTIES
      LABELS "dds;wall_time" ENVIRONMENT "CYCLONEDDS_URI=${CENTRIC_DDS_LOOPBACK}" TIMEOUT 400)
    math(EXPR domain "${domain} + 1")
  endforeach()

  # A controller process killed while its robot waits, and started again (domain 76): the
  # pieces go to the robots whose controllers are there.
  add_test(NAME app.dds_controller_comeback
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/controller_comeback.sh $<TARGET_FILE:centric_cli>
                   ${CMAKE_CURRENT_SOURCE_DIR}/scenes/two_controllers.yaml 76 ${CMAKE_CURRENT_BINARY_DIR}/cli_comeback)
  set_tests_properties(app.dds_controller_comeback PROPERTIES
    LABELS "dds;wall_time" ENVIRONMENT "CYCLONEDDS_URI=${CENTRIC_DDS_LOOPBACK}" TIMEOUT 120)

  # Two machines: network namespaces joined by a veth pair, a controller on each, load sharing
  # across both (domain 77; each side's DDS configured in the script). Needs root: skipped (77)
  # where namespaces cannot be made.
  add_test(NAME app.dds_two_hosts
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_hosts.sh $<TARGET_FILE:centric_cli>
                   ${PROJECT_SOURCE_DIR}/scenes/load_sharing.yaml 77 ${CMAKE_CURRENT_BINARY_DIR}/cli_two_hosts)
  set_tests_properties(app.dds_two_hosts PROPERTIES LABELS "dds;wall_time" SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# A second DDS implementation on the same wire (domain 75): eProsima Fast DDS with types that
# fastddsgen generates at build time from centric's IDL (without -typeobject: Cyclone 0.10
# rejects the type information Fast DDS then sends). Only where both are installed.
find_package(fastrtps QUIET)
find_program(CENTRIC_FASTDDSGEN fastddsgen)
if(fastrtps_FOUND AND CENTRIC_FASTDDSGEN)
  set(fastdds_gen ${CMAKE_CURRENT_BINARY_DIR}/fastdds)
  set(idl_dir ${PROJECT_SOURCE_DIR}/src/dds/idl)
  set(fastdds_sources)
  foreach(n builtin_interfaces std_msgs geometry_msgs sensor_msgs trajectory_msgs)
    list(APPEND fastdds_sources ${fastdds_gen}/${n}.cxx ${fastdds_gen}/${n}PubSubTypes.cxx)
  endforeach()
  add_custom_command(OUTPUT ${fastdds_sources}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${fastdds_gen}
    COMMAND ${CENTRIC_FASTDDSGEN} -replace -d ${fastdds_gen} -I ${idl_dir} ${idl_dir}/sensor_msgs.idl ${idl_dir}/trajectory_msgs.idl
    DEPENDS ${idl_dir}/builtin_interfaces.idl ${idl_dir}/std_msgs.idl ${idl_dir}/geometry_msgs.idl
            ${idl_dir}/sensor_msgs.idl ${idl_dir}/trajectory_msgs.idl
    COMMENT "fastddsgen: the ROS 2 message types for Fast DDS")
  # The generated code, compiled on its own (centric's warnings do not apply to it).
  add_library(centric_fastdds_msgs STATIC ${fastdds_sources})
  target_link_libraries(centric_fastdds_msgs PUBLIC fastrtps fastcdr)
  target_include_directories(centric_fastdds_msgs SYSTEM PUBLIC ${fastdds_gen})

  add_executable(fastdds_interop_tests fastdds_interop_test.cpp fastdds_peer.cpp)
  target_link_libraries(fastdds_interop_tests PRIVATE centric::dds centric_fastdds_msgs GTest::gtest GTest::gtest_main
                        centric_warnings)
  target_include_directories(fastdds_interop_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(fastdds_interop_tests PRIVATE CENTRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(fastdds_interop_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  gtest_discover_tests(fastdds_interop_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS dds ENVIRONMENT "CYCLONEDDS_URI=${CENTRIC_DDS_LOOPBACK}" TIMEOUT 60)
else()
  message(STATUS "Fast DDS or fastddsgen not found: the interoperability test is not built")
endif()
