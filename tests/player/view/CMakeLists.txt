np_add_test(np_player_view_tests
  SOURCES
    camera_test.cpp
    heightfield_mesh_test.cpp
    render_test.cpp
  LIBS np_player_view np_player_test_fixtures)
