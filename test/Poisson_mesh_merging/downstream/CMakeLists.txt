# A program of another CMake project that uses the installed package (test_install.cmake builds it
# against a temporary prefix): only find_package() and the imported target, no setting of its own.
cmake_minimum_required(VERSION 3.14)
project(pmm_downstream CXX)

find_package(Poisson_mesh_merging 1.0 REQUIRED)
message(STATUS "Poisson_mesh_merging ${Poisson_mesh_merging_VERSION} from ${Poisson_mesh_merging_DIR}, "
               "SuiteSparse: ${Poisson_mesh_merging_USES_SUITESPARSE}")

add_executable(pmm_downstream main.cpp)
target_link_libraries(pmm_downstream PRIVATE Poisson_mesh_merging::Poisson_mesh_merging)
# what the test expects the target to have brought (CGAL_POISSON_MESH_MERGING_USE_SUITESPARSE)
if(DEFINED PMM_EXPECT_SUITESPARSE)
  if(PMM_EXPECT_SUITESPARSE)
    target_compile_definitions(pmm_downstream PRIVATE PMM_EXPECT_SUITESPARSE=1)
  else()
    target_compile_definitions(pmm_downstream PRIVATE PMM_EXPECT_SUITESPARSE=0)
  endif()
endif()
