# Tests mirror the source tree: one Catch2 executable per library, each TEST_CASE its own CTest
# test (catch_discover_tests). Benchmarks under bench/ are programs that print CSV, not tests.
if(NP_BUILD_TESTS)
  add_subdirectory(support)
  foreach(dir atlas bake player e2e)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endif()
if(NP_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
