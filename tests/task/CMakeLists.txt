centric_test(service_directory_tests ${CMAKE_CURRENT_SOURCE_DIR}/service_directory_test.cpp)
target_link_libraries(service_directory_tests PRIVATE GTest::gmock)
target_compile_definitions(service_directory_tests PRIVATE CENTRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The pick strategy's tests.
include(${CMAKE_CURRENT_SOURCE_DIR}/pick_tests.cmake OPTIONAL)
