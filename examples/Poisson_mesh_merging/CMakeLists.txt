# The example programs. With PMM_BUILD_EXAMPLES=OFF (and PMM_BUILD_TESTS=ON: this directory is
# only added then) poisson_mesh_merge, the command-line program, is still built, as the CLI tests
# run it, and the others are left out of `all` (scripts/sanitize.sh); it is installed only with
# PMM_BUILD_EXAMPLES=ON.
file(GLOB pmm_example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(src ${pmm_example_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE Poisson_mesh_merging::Poisson_mesh_merging pmm_cgal_data)
  if(NOT PMM_BUILD_EXAMPLES AND NOT name STREQUAL "poisson_mesh_merge")
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endforeach()
target_link_libraries(poisson_mesh_merge PRIVATE ${CMAKE_DL_LIBS}) # dlsym (single-threaded BLAS)
if(PMM_BUILD_EXAMPLES)
  # its `demo` subcommand reads CGAL's meshes from this build tree (CGAL_DATA_DIR)
  install(TARGETS poisson_mesh_merge RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()
