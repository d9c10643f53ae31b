# The example programs; poisson_mesh_merge (the command-line program) is always built, as the CLI
# tests run it. PMM_BUILD_EXAMPLES=OFF leaves the others out of `all` (scripts/sanitize.sh).
option(PMM_BUILD_EXAMPLES "Build the example programs besides poisson_mesh_merge" ON)
file(GLOB pmm_example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src ${pmm_example_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE Poisson_mesh_merging)
  if(NOT PMM_BUILD_EXAMPLES AND NOT name STREQUAL "poisson_mesh_merge")
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endforeach()
