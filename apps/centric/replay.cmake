# replay.html: the writer, plus the viewer (page template, its script and style, three.js)
# embedded into centric_app at build time so the centric command needs no files beside it.
set(viewer_dir ${PROJECT_SOURCE_DIR}/viewer)
set(three_module ${viewer_dir}/node_modules/three/build/three.module.min.js)

# three.js comes from the npm registry through scripts/install-deps; it must match the pinned
# version, or the page would silently change with whatever is lying in node_modules.
file(READ ${viewer_dir}/package.json viewer_package)
string(JSON three_pinned GET "${viewer_package}" dependencies three)
set(three_installed "")
if(EXISTS ${viewer_dir}/node_modules/three/package.json)
  file(READ ${viewer_dir}/node_modules/three/package.json three_package)
  string(JSON three_installed GET "${three_package}" version)
endif()
if(NOT EXISTS ${three_module} OR NOT three_installed STREQUAL three_pinned)
  message(FATAL_ERROR "replay.html needs three.js ${three_pinned} in viewer/node_modules "
    "(found: '${three_installed}'); run scripts/install-deps (it runs npm ci in viewer/).")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${viewer_dir}/package.json ${viewer_dir}/node_modules/three/package.json)

set(replay_gen_dir ${CMAKE_CURRENT_BINARY_DIR}/replay_assets)
# function, file, texts it must not contain ("|"-separated; three.js is escaped when written).
# The page's own script and style go in as they are, so they must not close their element.
set(replay_assets
  replay_template_html ${viewer_dir}/src/replay.html ""
  replay_css ${viewer_dir}/src/replay.css "</style|<!--"
  replay_js ${viewer_dir}/src/replay.js "</script|<!--"
  three_module_js ${three_module} "")
set(replay_generated "")
while(replay_assets)
  list(POP_FRONT replay_assets function input forbid)
  set(output ${replay_gen_dir}/${function}.cpp)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${input} -DOUTPUT=${output} -DFUNCTION=${function}
            "-DFORBID=${forbid}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    DEPENDS ${input} ${CMAKE_CURRENT_SOURCE_DIR}/embed_text.cmake
    COMMENT "Embedding ${input}"
    VERBATIM)
  list(APPEND replay_generated ${output})
endwhile()

target_sources(centric_app PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/replay_html.cpp
  ${replay_generated})
