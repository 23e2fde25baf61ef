add_subdirectory(centric)
