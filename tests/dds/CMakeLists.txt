# The control over the network (label dds): DdsControl, ControllerHost and `centric serve` on
# loopback, each test on a DDS domain of its own (61-79) so parallel tests do not hear each other.
set(CENTRIC_DDS_LOOPBACK
  "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery><ParticipantIndex>auto</ParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>")

add_executable(dds_tests dds_control_test.cpp controller_host_test.cpp)
target_link_libraries(dds_tests PRIVATE centric::dds centric_dds_msgs GTest::gtest GTest::gtest_main centric_warnings)
target_include_directories(dds_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(dds_tests PRIVATE CENTRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(dds_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
gtest_discover_tests(dds_tests DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS dds ENVIRONMENT "CYCLONEDDS_URI=${CENTRIC_DDS_LOOPBACK}" TIMEOUT 60)

# The two commands as processes: the stacking scene remote as local, a killed controller, a
# killed commander (domains 71-73). Named app.* as the command's other tests: sanitizer runs
# that do not build the command leave them out.
if(TARGET centric_cli)
  set(mode_domain_same 71)
  set(mode_domain_killed 72)
  set(mode_domain_silent 73)
  foreach(mode same killed silent)
    add_test(NAME app.dds_stacking_${mode}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/serve_and_run.sh $<TARGET_FILE:centric_cli>
                     ${PROJECT_SOURCE_DIR}/scenes/stacking.yaml ${mode_domain_${mode}}
                     ${CMAKE_CURRENT_BINARY_DIR}/cli_stacking_${mode} ${mode})
    set_tests_properties(app.dds_stacking_${mode} PROPERTIES
      LABELS dds ENVIRONMENT "CYCLONEDDS_URI=${CENTRIC_DDS_LOOPBACK}" TIMEOUT 60)
  endforeach()
endif()
