# The installed package seen from another CMake project (CTest test test_install; run with
# cmake -P): configures PMM_SOURCE_DIR into a fresh build directory with the tests, examples and
# benchmarks off, installs it into a temporary prefix, checks that nothing of the build tree went
# into the installed config files, then configures downstream/ against the prefix
# (find_package(Poisson_mesh_merging)), builds it (Release) and runs it.
# Variables: PMM_SOURCE_DIR, PMM_WORK_DIR (emptied first), PMM_GENERATOR, PMM_CXX_COMPILER,
# PMM_WITH_SUITESPARSE (passed to the package), PMM_EXPECT_SUITESPARSE (whether the downstream
# program must see CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE).
cmake_minimum_required(VERSION 3.14)
foreach(v PMM_SOURCE_DIR PMM_WORK_DIR PMM_WITH_SUITESPARSE PMM_EXPECT_SUITESPARSE)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "test_install.cmake: ${v} is not set")
  endif()
endforeach()
set(build "${PMM_WORK_DIR}/package_build")
set(prefix "${PMM_WORK_DIR}/prefix")
set(downstream_build "${PMM_WORK_DIR}/downstream_build")
file(REMOVE_RECURSE "${PMM_WORK_DIR}")
file(MAKE_DIRECTORY "${PMM_WORK_DIR}")
set(generator)
if(PMM_GENERATOR)
  set(generator -G "${PMM_GENERATOR}")
endif()
set(compiler)
if(PMM_CXX_COMPILER)
  set(compiler "-DCMAKE_CXX_COMPILER=${PMM_CXX_COMPILER}")
endif()

function(run step)
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  string(TIMESTAMP t1 "%s")
  math(EXPR dt "${t1} - ${t0}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "test_install: ${step} failed (${rc}):\n${out}")
  endif()
  message(STATUS "test_install: ${step} done (${dt} s)")
  set(out "${out}" PARENT_SCOPE)
endfunction()

run("configuring the package" ${CMAKE_COMMAND} -S "${PMM_SOURCE_DIR}" -B "${build}" ${generator} ${compiler}
    -DCMAKE_BUILD_TYPE=Release -DPMM_BUILD_TESTS=OFF -DPMM_BUILD_EXAMPLES=OFF
    -DPMM_BUILD_BENCHMARKS=OFF -DPMM_WITH_SUITESPARSE=${PMM_WITH_SUITESPARSE})
if(EXISTS "${build}/cgal_data")
  message(FATAL_ERROR "test_install: CGAL's data was unpacked with the tests, examples and benchmarks off")
endif()
run("installing the package" ${CMAKE_COMMAND} --install "${build}" --prefix "${prefix}")

foreach(f include/CGAL/Poisson_mesh_merging/merge_meshes.h
          share/cmake/Poisson_mesh_merging/Poisson_mesh_mergingConfig.cmake
          share/cmake/Poisson_mesh_merging/Poisson_mesh_mergingConfigVersion.cmake
          share/cmake/Poisson_mesh_merging/Poisson_mesh_mergingTargets.cmake)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "test_install: ${f} was not installed")
  endif()
endforeach()
if(EXISTS "${prefix}/bin/poisson_mesh_merge")
  message(FATAL_ERROR "test_install: poisson_mesh_merge was installed with PMM_BUILD_EXAMPLES=OFF")
endif()
file(GLOB config_files "${prefix}/share/cmake/Poisson_mesh_merging/*.cmake")
foreach(f ${config_files})
  file(READ "${f}" text)
  foreach(s CGAL_DATA_DIR "${PMM_SOURCE_DIR}" "${PMM_WORK_DIR}")
    string(FIND "${text}" "${s}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "test_install: ${f} refers to '${s}' (the build tree)")
    endif()
  endforeach()
endforeach()

run("configuring downstream/" ${CMAKE_COMMAND} -S "${CMAKE_CURRENT_LIST_DIR}/downstream" -B "${downstream_build}"
    ${generator} ${compiler} -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}"
    -DPMM_EXPECT_SUITESPARSE=${PMM_EXPECT_SUITESPARSE})
run("building downstream/" ${CMAKE_COMMAND} --build "${downstream_build}")
run("running downstream/" "${downstream_build}/pmm_downstream")
message(STATUS "${out}")
