find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/*_test.cc goes into one GoogleTest binary (one link on a 2-core machine).
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(unit_tests ${TEST_SOURCES})
target_link_libraries(unit_tests PRIVATE towr_core GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE
  TOWR_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TOWR_CLI_PATH="$<TARGET_FILE:towr-cli>")
add_dependencies(unit_tests towr-cli)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60)

# End-to-end: every public problem solves and passes the independent check.
file(GLOB PROBLEM_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/problems/*.yaml)
foreach(p ${PROBLEM_FILES})
  get_filename_component(name ${p} NAME_WE)
  add_test(NAME e2e_${name}
           COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:towr-cli> -DPROBLEM=${p}
                   -DOUT=${CMAKE_BINARY_DIR}/e2e/${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/e2e_solve.cmake)
  set_tests_properties(e2e_${name} PROPERTIES TIMEOUT 600)
endforeach()
