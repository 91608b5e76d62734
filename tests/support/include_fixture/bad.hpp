#pragma once
// Fixture of the pure-core include check (tests/check_includes.cmake): line 4 must be reported.
#include <vector>
#include <opencv2/core.hpp>
#include "include_fixture/bad.hpp"
