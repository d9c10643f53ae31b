# Poisson_mesh_merging: header-only CGAL-style package.
cmake_minimum_required(VERSION 3.14)
project(Poisson_mesh_merging VERSION 1.0.0 LANGUAGES CXX)

option(PMM_BUILD_TESTS "Build the test suite (CTest); it also builds poisson_mesh_merge, which the CLI tests run" ON)
option(PMM_BUILD_EXAMPLES "Build the example programs and install poisson_mesh_merge" ON)
option(PMM_BUILD_BENCHMARKS "Build the benchmark executables" ON)
# SuiteSparse (Debian: libsuitesparse-dev, with libopenblas0-pthread as the BLAS): CHOLMOD and
# UMFPACK factor the package's sparse systems several times faster than Eigen's SimplicialLDLT and
# SparseLU, the fallbacks.
option(PMM_WITH_SUITESPARSE "Use CHOLMOD and UMFPACK (SuiteSparse) for the sparse factorisations when found" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Without NDEBUG, CGAL 5.5 re-validates the mesh in the preconditions of every
# PMP::construct_point() call, i.e. once per point located on the target.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(Boost 1.70 REQUIRED)
find_package(Threads REQUIRED)
include(cmake/Poisson_mesh_mergingSuiteSparse.cmake)
pmm_add_suitesparse_target(${PMM_WITH_SUITESPARSE})
if(PMM_USES_SUITESPARSE)
  message(STATUS "Poisson_mesh_merging: SuiteSparse found (${PMM_CHOLMOD_LIBRARY}, ${PMM_UMFPACK_LIBRARY})")
elseif(PMM_WITH_SUITESPARSE)
  message(STATUS "Poisson_mesh_merging: SuiteSparse not found, Eigen's solvers are used")
endif()

# The package: Poisson_mesh_merging::Poisson_mesh_merging, in the build tree (alias) and installed.
add_library(Poisson_mesh_merging INTERFACE)
add_library(Poisson_mesh_merging::Poisson_mesh_merging ALIAS Poisson_mesh_merging)
set_target_properties(Poisson_mesh_merging PROPERTIES EXPORT_NAME Poisson_mesh_merging)
target_include_directories(Poisson_mesh_merging INTERFACE
                           "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
                           "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_compile_features(Poisson_mesh_merging INTERFACE cxx_std_17)
# (CGAL::CGAL is an alias of CGAL's target CGAL: the installed target names the alias, as users do)
target_link_libraries(Poisson_mesh_merging INTERFACE
                      "$<BUILD_INTERFACE:CGAL::CGAL>" "$<INSTALL_INTERFACE:CGAL::CGAL>"
                      CGAL::Eigen3_support Boost::boost Threads::Threads Poisson_mesh_merging::SuiteSparse)

# CGAL's example meshes (Debian package libcgal-demo) for the tests, examples and benchmarks: a
# build-tree matter, not part of the installed target. Unpacked once at configure time; their
# directory is the compile definition CGAL_DATA_DIR of the internal target pmm_cgal_data.
if(PMM_BUILD_TESTS OR PMM_BUILD_EXAMPLES OR PMM_BUILD_BENCHMARKS)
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
  add_library(pmm_cgal_data INTERFACE)
  target_compile_definitions(pmm_cgal_data INTERFACE "CGAL_DATA_DIR=\"${CGAL_DATA_DIR}\"")
endif()

if(PMM_BUILD_TESTS)
  enable_testing()
endif()
# With PMM_BUILD_EXAMPLES=OFF and PMM_BUILD_TESTS=ON, poisson_mesh_merge is still built (not
# installed) for the CLI tests, the other examples are left out of `all`.
if(PMM_BUILD_EXAMPLES OR PMM_BUILD_TESTS)
  add_subdirectory(examples/Poisson_mesh_merging)
endif()
if(PMM_BUILD_TESTS)
  add_subdirectory(test/Poisson_mesh_merging)
endif()
# `cmake --build build --target doc`: the HTML manual (not part of `all`)
add_subdirectory(doc)
if(PMM_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Poisson_mesh_merging)
endif()

# ---- install: the headers, the target and the package's config files ----
install(DIRECTORY include/CGAL DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" FILES_MATCHING PATTERN "*.h")
install(TARGETS Poisson_mesh_merging EXPORT Poisson_mesh_mergingTargets)
set(PMM_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/Poisson_mesh_merging"
    CACHE STRING "Where the package's CMake config files are installed (relative to the prefix)")
install(EXPORT Poisson_mesh_mergingTargets NAMESPACE Poisson_mesh_merging::
        DESTINATION "${PMM_INSTALL_CMAKEDIR}")
# the config file records whether this build uses SuiteSparse, and where it was found (hints)
if(PMM_USES_SUITESPARSE)
  set(PMM_SUITESPARSE_CHOICE "with SuiteSparse (PMM_WITH_SUITESPARSE=ON, found)")
  get_filename_component(pmm_cholmod_dir "${PMM_CHOLMOD_LIBRARY}" DIRECTORY)
  get_filename_component(pmm_umfpack_dir "${PMM_UMFPACK_LIBRARY}" DIRECTORY)
  set(pmm_hints "${PMM_SUITESPARSE_INCLUDE_DIR}" "${pmm_cholmod_dir}" "${pmm_umfpack_dir}")
  list(REMOVE_DUPLICATES pmm_hints)
  string(REPLACE ";" "\" \"" PMM_SUITESPARSE_HINTS "\"${pmm_hints}\"")
elseif(PMM_WITH_SUITESPARSE)
  set(PMM_SUITESPARSE_CHOICE "without SuiteSparse (PMM_WITH_SUITESPARSE=ON, not found)")
  set(PMM_SUITESPARSE_HINTS "")
else()
  set(PMM_SUITESPARSE_CHOICE "without SuiteSparse (PMM_WITH_SUITESPARSE=OFF)")
  set(PMM_SUITESPARSE_HINTS "")
endif()
configure_package_config_file(cmake/Poisson_mesh_mergingConfig.cmake.in
                              "${CMAKE_CURRENT_BINARY_DIR}/Poisson_mesh_mergingConfig.cmake"
                              INSTALL_DESTINATION "${PMM_INSTALL_CMAKEDIR}")
# header-only: the version file does not check the consumer's pointer size
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/Poisson_mesh_mergingConfigVersion.cmake"
                                 COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/Poisson_mesh_mergingConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/Poisson_mesh_mergingConfigVersion.cmake"
              cmake/Poisson_mesh_mergingSuiteSparse.cmake
        DESTINATION "${PMM_INSTALL_CMAKEDIR}")
