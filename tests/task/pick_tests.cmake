# Included by tests/task/CMakeLists.txt: the pick strategy's tests.
centric_test(task_tests ${CMAKE_CURRENT_SOURCE_DIR}/pick_strategy_test.cpp)
