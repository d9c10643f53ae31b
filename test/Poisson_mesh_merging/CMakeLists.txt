# One Boost.Test executable per public header (test_<header>.cpp); each suite is one CTest test.
file(GLOB pmm_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
foreach(src ${pmm_test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE Poisson_mesh_merging Boost::unit_test_framework)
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
target_link_libraries(test_fuzz_corpus PRIVATE Poisson_mesh_merging)
add_test(NAME test_fuzz_corpus COMMAND test_fuzz_corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
set_tests_properties(test_fuzz_corpus PROPERTIES TIMEOUT 600)

# the HTML manual as users read it: Doxygen without a warning, no CGAL command left as text, the
# demo's figures on the main page, the examples included (scripts/doc.sh; skipped, exit 77, where
# doxygen is not installed)
add_test(NAME test_doc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/../../scripts/doc.sh
                               ${CMAKE_CURRENT_BINARY_DIR}/doc)
set_tests_properties(test_doc PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
