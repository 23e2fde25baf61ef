centric_test(frame_graph_tests frame_graph_test.cpp frame_graph_property_test.cpp frame_graph_concurrency_test.cpp)
centric_test(object_tests physical_object_test.cpp cylinder_workpiece_test.cpp mesh_workpiece_test.cpp)
target_compile_definitions(object_tests PRIVATE CENTRIC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
centric_test(mesh_tests mesh_file_test.cpp mesh_mass_test.cpp)
centric_test(frame_graph_tf2_tests frame_graph_tf2_test.cpp)
target_link_libraries(frame_graph_tf2_tests PRIVATE centric_tf2_peer)
# The shipped part mesh is what its generator writes (edit the script, then regenerate the file).
find_program(CENTRIC_PYTHON3 python3)
if(CENTRIC_PYTHON3)
  add_test(NAME models.flanged_hex_is_generated
           COMMAND sh -c "\"${CENTRIC_PYTHON3}\" \"$0/make_flanged_hex.py\" | cmp - \"$0/flanged_hex.obj\""
                   ${PROJECT_SOURCE_DIR}/models/parts)
endif()
