# Shared test fixtures: temporary directories, tolerance helpers, running the CLIs.
add_library(np_test_support STATIC temp_dir.cpp run_command.cpp)
target_include_directories(np_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_test_support PUBLIC Catch2::Catch2 PRIVATE np_warnings)
# Where test executables find the built CLIs and the source tree's data/ and configs/.
target_compile_definitions(np_test_support PUBLIC
  NP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NP_BINARY_DIR="${PROJECT_BINARY_DIR}")

# np_add_test(NAME SOURCES... LIBS ...): one Catch2 executable, each TEST_CASE registered with CTest.
# A sanitized build runs the simulation tests some 50 times slower, hence its longer limit.
function(np_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Catch2::Catch2WithMain np_test_support np_warnings ${ARG_LIBS})
  set(timeout 300)
  if(NP_SANITIZE OR NP_TSAN)
    set(timeout 1800)
  endif()
  # --warn NoTests: a test whose name the discovery mangled (a bracket in it, say) matches
  # nothing and must fail rather than pass having run nothing.
  # Labelled by executable, so that a preset can pick one library's tests (tsan: the simulation).
  catch_discover_tests(${name} EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT ${timeout} LABELS ${name})
endfunction()
