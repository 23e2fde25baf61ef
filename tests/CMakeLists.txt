find_package(GTest REQUIRED)
include(GoogleTest)

# centric_test(<name> <sources...>): one GoogleTest program, each of its tests a CTest test.
function(centric_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE centric::centric GTest::gtest GTest::gtest_main centric_warnings)
  # Shared helpers: #include "support/test_support.hpp".
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(peers)
add_subdirectory(math)
add_subdirectory(world)
add_subdirectory(robot)
add_subdirectory(motion)
add_subdirectory(control)
add_subdirectory(command)
add_subdirectory(task)
add_subdirectory(scene)
if(CENTRIC_BUILD_APPS)
  add_subdirectory(app)
endif()
# An installed, sanitized static library cannot link into an unsanitized consumer.
if(NOT CENTRIC_SANITIZE_ADDRESS AND NOT CENTRIC_SANITIZE_THREAD)
  add_subdirectory(install)
endif()
