cmake_minimum_required(VERSION 3.25)
# HDF5's CMake module needs both C and CXX enabled.
project(noodlepan VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(NP_WERROR "Treat compiler warnings as errors" OFF)
option(NP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NP_TSAN "Build with ThreadSanitizer (the tsan preset)" OFF)
# NP_ASSERT (atlas/np_assert.hpp) guards index bookkeeping; only the release preset's benchmarks
# turn it off. Not keyed on NDEBUG: RelWithDebInfo, the default and CI build, defines NDEBUG.
option(NP_ASSERTS "Check NP_ASSERT conditions" ON)
option(NP_BUILD_TESTS "Build the Catch2 test suite" ON)
option(NP_BUILD_BENCH "Build the benchmark programs under tests/bench" ON)
option(NP_BUILD_PLAYER "Build the real-time player (SDL2, OpenGL, xwiimote)" ON)
# NP_FUZZ builds the libFuzzer harnesses of tests/fuzz (clang only; the fuzz preset, scripts/fuzz).
option(NP_FUZZ "Build the libFuzzer harnesses under tests/fuzz (needs clang)" OFF)

# Determinism: no fused multiply-add contraction, no fast-math, anywhere.
add_compile_options(-ffp-contract=off -fno-fast-math)

# Warnings for our own targets only (dependencies come in as SYSTEM includes).
add_library(np_warnings INTERFACE)
target_compile_options(np_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${NP_WERROR}>:-Werror>)

if(NP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(NP_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(NP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NP_FUZZ needs clang (libFuzzer): configure with the fuzz preset")
  endif()
  # Coverage feedback and sanitizers in our code; only the harnesses link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(NOT NP_ASSERTS)
  add_compile_definitions(NP_ASSERTS_OFF)
endif()

# ---- dependencies: Debian packages, found with find_package / pkg-config ----
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
# SHA-256 of the source clip in each atlas manifest.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
if(NP_BUILD_PLAYER)
  find_package(SDL2 REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
  # xwiimote ships no CMake config, only a pkg-config file.
  pkg_check_modules(XWIIMOTE REQUIRED IMPORTED_TARGET libxwiimote)
  pkg_check_modules(SYSTEMD REQUIRED IMPORTED_TARGET libsystemd)  # sd_notify for the kiosk unit
endif()
if(NP_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(CTest)
  include(Catch)
endif()

add_subdirectory(atlas)
add_subdirectory(bake)
if(NP_BUILD_PLAYER)
  add_subdirectory(player)
endif()
if(NP_BUILD_TESTS OR NP_BUILD_BENCH)
  add_subdirectory(tests)
endif()
if(NP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
add_subdirectory(packaging)
