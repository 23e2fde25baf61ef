# centric_app_test(<name> <sources...>): a GoogleTest program against the centric command's library.
function(centric_app_test name)
  centric_test(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE centric_app)
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/run_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/replay_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/plot_tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/bad_input_tests.cmake OPTIONAL)
