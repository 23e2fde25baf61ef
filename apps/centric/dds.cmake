# The control over the network: `centric serve` and `centric run --control dds`, where
# centric_dds is built (Cyclone DDS found).
if(TARGET centric_dds)
  target_sources(centric_app PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/serve_scene.cpp)
  target_link_libraries(centric_app PUBLIC centric::dds)
  target_compile_definitions(centric_app PUBLIC CENTRIC_HAVE_DDS=1)
endif()
