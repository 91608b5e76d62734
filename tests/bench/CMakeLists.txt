# Benchmark programs: each prints CSV figures (never a timed test). Run them from a release build:
#   cmake --preset release && cmake --build --preset release && build/release/tests/bench/bench_sim
function(np_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE np_warnings ${ARG_LIBS})
endfunction()

# Each engineer adds their benchmark below, guarded so the tree builds while others land.
if(TARGET np_sim)
  np_add_bench(bench_sim SOURCES bench_sim.cpp LIBS np_sim)
endif()
if(TARGET np_player_model)
  np_add_bench(bench_player_model SOURCES bench_player_model.cpp LIBS np_player_model)
endif()
if(TARGET np_render)
  np_add_bench(bench_render SOURCES bench_render.cpp LIBS np_render np_clip)
endif()
if(TARGET np_clip)
  np_add_bench(bench_clip_io SOURCES bench_clip_io.cpp LIBS np_clip)
endif()
