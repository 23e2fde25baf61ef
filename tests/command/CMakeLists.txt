centric_test(command_tests command_test.cpp blend_sequence_test.cpp command_abort_test.cpp)
include(${CMAKE_CURRENT_LIST_DIR}/load_sharing.cmake)
