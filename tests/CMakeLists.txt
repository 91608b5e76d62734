# Tests mirror the source tree: one Catch2 executable per library, each TEST_CASE its own CTest
# test (catch_discover_tests). Benchmarks under bench/ are programs that print CSV, not tests.
if(NP_BUILD_TESTS)
  # The pure cores include only the standard library, Eigen and their own headers; the
  # fixture's foreign include must be reported with its file and line.
  add_test(NAME pure_core_includes COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
           "-DDIRS=bake/sim;player/model" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
  add_test(NAME pure_core_includes_reports_offender COMMAND ${CMAKE_COMMAND}
           -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/support -DDIRS=include_fixture
           -P ${CMAKE_CURRENT_SOURCE_DIR}/check_includes.cmake)
  set_tests_properties(pure_core_includes_reports_offender PROPERTIES
                       PASS_REGULAR_EXPRESSION "include_fixture/bad.hpp:4: #include <opencv2/core.hpp>")
  add_subdirectory(support)
  foreach(dir atlas bake player e2e soak slurm)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
if(NP_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
