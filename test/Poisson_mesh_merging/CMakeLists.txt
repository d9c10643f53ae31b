find_package(Boost 1.70 REQUIRED COMPONENTS unit_test_framework)
option(PMM_TEST_INSTALL "Test the installed package from a downstream CMake project (test_install)" ON)

# One Boost.Test executable per public header (test_<header>.cpp); each suite is one CTest test.
file(GLOB pmm_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
foreach(src ${pmm_test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE Poisson_mesh_merging::Poisson_mesh_merging pmm_cgal_data
                        Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME ${name} COMMAND ${name} --log_level=test_suite --report_level=short)
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()
# the whole pipeline on real meshes: about 14 s natively, some 50 times that under the sanitizers
set_tests_properties(test_merge_meshes PROPERTIES TIMEOUT 1500)

# the command-line program, end to end (exit codes, messages, the select -> merge chain)
add_test(NAME test_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh
                               $<TARGET_FILE:poisson_mesh_merge> ${CGAL_DATA_DIR})
set_tests_properties(test_cli PROPERTIES TIMEOUT 600)

# hostile input: exit codes, messages, no file changed, within seconds
add_test(NAME test_cli_hostile COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_hostile.sh
                                       $<TARGET_FILE:poisson_mesh_merge> ${CGAL_DATA_DIR})
set_tests_properties(test_cli_hostile PROPERTIES TIMEOUT 600)

# the fuzz targets on their corpus (seeds and the inputs that once failed: regression tests)
add_executable(test_fuzz_corpus fuzz/test_fuzz_corpus.cpp)
target_link_libraries(test_fuzz_corpus PRIVATE Poisson_mesh_merging::Poisson_mesh_merging pmm_cgal_data)
add_test(NAME test_fuzz_corpus COMMAND test_fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
set_tests_properties(test_fuzz_corpus PROPERTIES TIMEOUT 600)

# the HTML manual as users read it: Doxygen without a warning, no CGAL command left as text, the
# demo's figures on the main page, the examples included (scripts/doc.sh; skipped, exit 77, where
# doxygen is not installed)
add_test(NAME test_doc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../../scripts/doc.sh
                               ${CMAKE_CURRENT_BINARY_DIR}/doc)
set_tests_properties(test_doc PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# the installed package seen from another CMake project: this source tree configured into a fresh
# build directory with the tests, examples and benchmarks off, installed into a temporary prefix,
# and downstream/ (one file calling merge_meshes()) configured against it with find_package(),
# built and run (test_install.cmake; work files in test_install/ of this build directory)
if(PMM_TEST_INSTALL)
  add_test(NAME test_install COMMAND ${CMAKE_COMMAND}
           -DPMM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
           -DPMM_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/test_install
           -DPMM_GENERATOR=${CMAKE_GENERATOR}
           -DPMM_CXX_COMPILER=${CMAKE_CXX_COMPILER}
           -DPMM_WITH_SUITESPARSE=${PMM_WITH_SUITESPARSE}
           -DPMM_EXPECT_SUITESPARSE=${PMM_USES_SUITESPARSE}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/test_install.cmake)
  # most of it is compiling downstream/ (about 110 s alone on 2 cores): started first, so that the
  # other tests run beside it
  set_tests_properties(test_install PROPERTIES TIMEOUT 900 COST 1000)
endif()
