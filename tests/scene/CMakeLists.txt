include(${CMAKE_CURRENT_SOURCE_DIR}/parser_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/cell_tests.cmake OPTIONAL)
