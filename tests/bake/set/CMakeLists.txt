np_add_test(np_set_tests
  SOURCES set_file_test.cpp sweep_test.cpp batch_test.cpp
  LIBS np_set)
