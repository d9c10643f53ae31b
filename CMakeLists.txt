# Poisson_mesh_merging: header-only CGAL-style package.
cmake_minimum_required(VERSION 3.14)
project(Poisson_mesh_merging CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Without NDEBUG, CGAL 5.5 re-validates the mesh in the preconditions of every
# PMP::construct_point() call, i.e. once per point located on the target.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(Boost 1.70 REQUIRED COMPONENTS unit_test_framework)

# CGAL's example meshes (Debian package libcgal-demo), unpacked once at configure time.
set(PMM_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz"
    CACHE FILEPATH "CGAL data archive (libcgal-demo)")
set(CGAL_DATA_DIR "${CMAKE_BINARY_DIR}/cgal_data/data")
if(NOT EXISTS "${CGAL_DATA_DIR}/meshes")
  if(EXISTS "${PMM_CGAL_DATA_ARCHIVE}")
    file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/cgal_data")
    execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${PMM_CGAL_DATA_ARCHIVE}" data/meshes
                    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}/cgal_data" RESULT_VARIABLE pmm_untar)
    if(NOT pmm_untar EQUAL 0)
      message(FATAL_ERROR "Could not unpack ${PMM_CGAL_DATA_ARCHIVE}")
    endif()
  else()
    message(WARNING "CGAL data archive not found (${PMM_CGAL_DATA_ARCHIVE}): install libcgal-demo;"
                    " tests and examples that need CGAL's meshes will fail.")
  endif()
endif()

add_library(Poisson_mesh_merging INTERFACE)
target_include_directories(Poisson_mesh_merging INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(Poisson_mesh_merging INTERFACE CGAL::CGAL CGAL::Eigen3_support)
target_compile_definitions(Poisson_mesh_merging INTERFACE
                           "CGAL_DATA_DIR=\"${CGAL_DATA_DIR}\"")

# SuiteSparse (Debian: libsuitesparse-dev, with libopenblas0-pthread as the BLAS): CHOLMOD and
# UMFPACK factor the package's sparse systems several times faster than Eigen's SimplicialLDLT and
# SparseLU, the fallbacks.
option(PMM_WITH_SUITESPARSE "Use CHOLMOD and UMFPACK (SuiteSparse) for the sparse factorisations when found" ON)
if(PMM_WITH_SUITESPARSE)
  find_path(PMM_SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(PMM_CHOLMOD_LIBRARY cholmod)
  find_library(PMM_UMFPACK_LIBRARY umfpack)
  if(PMM_SUITESPARSE_INCLUDE_DIR AND EXISTS "${PMM_SUITESPARSE_INCLUDE_DIR}/umfpack.h"
     AND PMM_CHOLMOD_LIBRARY AND PMM_UMFPACK_LIBRARY)
    message(STATUS "Poisson_mesh_merging: SuiteSparse found (${PMM_CHOLMOD_LIBRARY}, ${PMM_UMFPACK_LIBRARY})")
    target_include_directories(Poisson_mesh_merging INTERFACE "${PMM_SUITESPARSE_INCLUDE_DIR}")
    target_link_libraries(Poisson_mesh_merging INTERFACE "${PMM_UMFPACK_LIBRARY}" "${PMM_CHOLMOD_LIBRARY}")
    target_compile_definitions(Poisson_mesh_merging INTERFACE CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE)
  else()
    message(STATUS "Poisson_mesh_merging: SuiteSparse not found, Eigen's solvers are used")
  endif()
endif()
find_package(Threads REQUIRED)
target_link_libraries(Poisson_mesh_merging INTERFACE Threads::Threads)

enable_testing()
add_subdirectory(examples/Poisson_mesh_merging)
add_subdirectory(test/Poisson_mesh_merging)
add_subdirectory(doc)
option(PMM_BUILD_BENCHMARKS "Build the benchmark executables" ON)
if(PMM_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Poisson_mesh_merging)
endif()
