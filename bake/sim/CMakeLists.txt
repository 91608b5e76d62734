# np_sim: the pure spring-mass noodle model (SPEC part A). Eigen and Threads only: no I/O.
add_library(np_sim
  model.cpp
  placement.cpp
  rng.cpp
  thread_pool.cpp
  forces.cpp
  integrate_explicit_euler.cpp
  integrate_symplectic_euler.cpp
  integrate_xpbd.cpp
  tools.cpp
  broadphase.cpp
  broadphase_brute.cpp
  broadphase_grid.cpp
  pair_cache.cpp
  narrowphase.cpp
  closest_batch.cpp
  contact_impulse.cpp
  contact_thesis.cpp
  pan.cpp
  pan_motion.cpp
  stats.cpp
  rest.cpp
  schedule.cpp
  step.cpp
)
target_include_directories(np_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_sim PUBLIC Eigen3::Eigen Threads::Threads PRIVATE np_warnings)
# The lane kernels take square roots per lane; without errno to set, each is one instruction
# (and the four of a vector one vector instruction). Results are unchanged.
set_source_files_properties(integrate_xpbd.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
