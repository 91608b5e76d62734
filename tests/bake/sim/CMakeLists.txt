# np_sim_tests: the spring-mass model (bake/sim), one TEST_CASE per CTest test.
np_add_test(np_sim_tests
  SOURCES
    forces_test.cpp
    segment_distance_test.cpp
    contact_test.cpp
    pan_test.cpp
    moving_pan_test.cpp
    broadphase_test.cpp
    pair_cache_test.cpp
    step_test.cpp
    rest_test.cpp
    integrator_test.cpp
    placement_test.cpp
    tools_test.cpp
    rng_test.cpp
    thread_pool_test.cpp
  LIBS np_sim
)
