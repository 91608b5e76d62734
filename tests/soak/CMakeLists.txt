# The soaked player (issue 18): np_soak_model drives the player's model and input path for a
# million frames of random play; a short run of it and of its checks is a test, the long runs
# (and the full player's, tests/soak/soak-player) are programs that print figures.
# The allocation counter replaces operator new, which clang's static sanitizer runtimes also define.
if(NOT TARGET np_player_app OR NP_FUZZ)
  return()
endif()

add_library(np_soak STATIC random_visitor.cpp soak_run.cpp soak_alloc.cpp)
target_include_directories(np_soak PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_soak PUBLIC np_player_app PRIVATE np_warnings)

add_executable(np_soak_model soak_player_model.cpp)
target_link_libraries(np_soak_model PRIVATE np_soak np_warnings)

if(NP_BUILD_TESTS)
  np_add_test(np_soak_tests SOURCES soak_test.cpp controller_replug_test.cpp clip_log_test.cpp LIBS np_soak)
  # Seconds, not minutes: every check of the long soak over 20,000 frames, through the program's exit code.
  add_test(NAME soak_model_short COMMAND np_soak_model --frames 20000 --warmup 5000 --rss-every 1000 --seed 7)
  set_tests_properties(soak_model_short PROPERTIES TIMEOUT 300 LABELS np_soak_tests)
endif()
