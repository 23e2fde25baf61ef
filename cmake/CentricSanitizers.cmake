# Sanitizers apply to every target of the build, so that tests, benches and the library agree.
# Their reports need file and line, not variables: line tables only (-g1) keep each statically
# linked test program a fraction of its full-debug size, and the sanitizer builds within the disk
# a CI machine has.
if(CENTRIC_SANITIZE_ADDRESS)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CENTRIC_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=thread)
endif()
