# The pure cores (STYLE 1: no I/O, no window, no devices) include only the standard library,
# Eigen, their own headers and atlas/np_assert.hpp (header-only, standard library only). CMake's
# link lines catch a stray library only once it is linked; this catches the include itself.
#   cmake -DSOURCE_DIR=<repo> -DDIRS="bake/sim;player/model" -P check_includes.cmake
# Each DIR may include its own headers ("DIR/...") and those of the other DIRS named.
cmake_minimum_required(VERSION 3.25)
set(std_headers
  algorithm any array atomic barrier bit bitset cassert cctype cerrno cfenv cfloat charconv chrono
  cinttypes climits clocale cmath compare complex concepts condition_variable coroutine csetjmp
  csignal cstdarg cstddef cstdint cstdio cstdlib cstring ctime cuchar cwchar cwctype deque
  exception execution expected filesystem format forward_list fstream functional future
  initializer_list iomanip ios iosfwd iostream istream iterator latch limits list locale map
  memory memory_resource mutex new numbers numeric optional ostream queue random ranges ratio
  regex scoped_allocator semaphore set shared_mutex source_location span sstream stack
  stdexcept stop_token streambuf string string_view syncstream system_error thread tuple
  type_traits typeindex typeinfo unordered_map unordered_set utility valarray variant vector
  version)
# Compiler intrinsics (the pool's pause, the grid's SSE2): part of the compiler, not a library.
set(intrinsic_headers emmintrin.h immintrin.h)

set(own "")
foreach(dir IN LISTS DIRS)
  list(APPEND own "${dir}/")
endforeach()
set(failures "")
foreach(dir IN LISTS DIRS)
  file(GLOB files "${SOURCE_DIR}/${dir}/*.hpp" "${SOURCE_DIR}/${dir}/*.cpp" "${SOURCE_DIR}/${dir}/*.inl")
  foreach(path IN LISTS files)
    file(STRINGS "${path}" lines)
    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([<\"])([^>\"]+)[>\"]")
        continue()
      endif()
      set(name "${CMAKE_MATCH_2}")
      set(ok OFF)
      if(CMAKE_MATCH_1 STREQUAL "<")
        if(name IN_LIST std_headers OR name IN_LIST intrinsic_headers OR name MATCHES "^Eigen/")
          set(ok ON)
        endif()
      elseif(name STREQUAL "atlas/np_assert.hpp")
        set(ok ON)
      else()
        foreach(prefix IN LISTS own)
          string(FIND "${name}" "${prefix}" at)
          if(at EQUAL 0)
            set(ok ON)
          endif()
        endforeach()
      endif()
      if(NOT ok)
        file(RELATIVE_PATH rel "${SOURCE_DIR}" "${path}")
        string(APPEND failures "${rel}:${n}: ${line}\n")
      endif()
    endforeach()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "pure core includes something other than the standard library, Eigen or "
                      "its own headers:\n${failures}")
endif()
message(STATUS "includes of ${DIRS}: standard library, Eigen and own headers only")
