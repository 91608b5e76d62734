// Writes the tests' tiny atlas into argv[1] (for trying the player by hand without a bake).
#include <iostream>

#include "tests/player/app/tiny_atlas.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: np_make_tiny_atlas DIR\n";
    return 2;
  }
  np::test::write_tiny_atlas(argv[1]);
  return 0;
}
