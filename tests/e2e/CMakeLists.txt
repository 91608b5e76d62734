# End-to-end tests: run the built CLIs as child processes (tests/support/run_command.hpp) and
# check exit codes, one-line errors and the files they write.

# bake simulate / bake validate (bake-io)
np_add_test(np_e2e_simulate_tests
  SOURCES simulate_cli_test.cpp
  LIBS np_clip hdf5::hdf5 nlohmann_json::nlohmann_json)
add_dependencies(np_e2e_simulate_tests bake)

# configs/serving.yaml (issue 16): bake validate accepts it; the portion it promises. No bake.
np_add_test(np_e2e_serving_scene_tests
  SOURCES serving_scene_test.cpp
  LIBS np_scene)
add_dependencies(np_e2e_serving_scene_tests bake)

# bake render / info / run (render)
np_add_test(np_e2e_render_tests
  SOURCES render_cli_test.cpp
  LIBS np_clip np_atlas np_atlas_images nlohmann_json::nlohmann_json opencv_core opencv_videoio)
add_dependencies(np_e2e_render_tests bake)

# bake set / bake info on a set (clip sets)
np_add_test(np_e2e_set_tests
  SOURCES set_cli_test.cpp
  LIBS np_clip np_atlas nlohmann_json::nlohmann_json)
add_dependencies(np_e2e_set_tests bake)
# bake set --status / --clip / --manifest-only / --slurm --dry-run (batch bakes)
np_add_test(np_e2e_set_batch_tests
  SOURCES set_batch_test.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(np_e2e_set_batch_tests bake)

# player (player-app): headless replays on the tests' tiny atlas
if(TARGET player)
  np_add_test(np_e2e_player_tests
    SOURCES player_cli_test.cpp
    LIBS np_player_test_fixtures opencv_core opencv_imgcodecs opencv_videoio)
  add_dependencies(np_e2e_player_tests player)
endif()

# The player as a kiosk service (issue 21): the health line and sd_notify.
if(TARGET player)
  np_add_test(np_e2e_player_service_tests
    SOURCES player_service_test.cpp
    LIBS np_player_test_fixtures)
  add_dependencies(np_e2e_player_service_tests player)
endif()
# The systemd unit, checked offline with `systemd-analyze verify` against this build's player.
find_program(NP_SYSTEMD_ANALYZE systemd-analyze)
if(TARGET player AND NP_SYSTEMD_ANALYZE)
  add_test(NAME np_e2e_player_unit_verify
    COMMAND ${CMAKE_COMMAND} -DANALYZE=${NP_SYSTEMD_ANALYZE}
      -DUNIT=${PROJECT_SOURCE_DIR}/packaging/systemd/noodlepan-player.service
      -DPLAYER=$<TARGET_FILE:player> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/unit-verify
      -P ${CMAKE_CURRENT_SOURCE_DIR}/verify_unit.cmake)
endif()

# The bad-input corpus (tests/bad-inputs/): every reader of outside input, both programs.
if(TARGET player)
  add_library(np_bad_inputs STATIC bad_inputs.cpp)
  target_link_libraries(np_bad_inputs PUBLIC np_test_support PRIVATE np_player_test_fixtures np_warnings)
  np_add_test(np_e2e_bad_input_tests
    SOURCES bad_inputs_test.cpp
    LIBS np_bad_inputs)
  add_dependencies(np_e2e_bad_input_tests bake player)
endif()
