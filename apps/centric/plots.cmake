# trace.csv and joints.svg, and the helpers they share (number text, axes, decimation, checks).
target_sources(centric_app PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/number_text.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/recording_checks.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/svg_axes.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plot_decimation.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trace_csv.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/trace_reader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/joint_envelope.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/joints_svg.cpp)
