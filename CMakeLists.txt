cmake_minimum_required(VERSION 3.25)
project(dampsel VERSION 0.1.0 LANGUAGES CXX)

option(DAMPSEL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(DAMPSEL_BUILD_BENCHMARKS "Build the Google Benchmark programs (not run by CI)" ON)
option(DAMPSEL_SANITIZE "Instrument everything with ASan and UBSan (tools/sanitize.sh; not run by CI)" OFF)
option(DAMPSEL_FUZZ "Build the libFuzzer targets with ASan and UBSan (clang only; tools/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every dependency comes from Debian 12 packages (see tools/install-deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CLI11 REQUIRED)
find_package(LAPACK REQUIRED)
find_library(SLICOT_LIBRARY NAMES slicot REQUIRED)
find_path(LAPACKE_INCLUDE_DIR lapacke.h REQUIRED)
find_library(LAPACKE_LIBRARY NAMES lapacke REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra)
if(DAMPSEL_SANITIZE)
  # tools/sanitize.sh: the whole suite under AddressSanitizer and
  # UndefinedBehaviorSanitizer. Eigen frees through its own aligned allocator
  # when it sees ASan, but Debian's libceres.a, built without it, resizes with
  # plain malloc; both must use malloc (16-byte aligned on x86-64 glibc and
  # under ASan), or a matrix Ceres resized is freed wrongly.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
                      -DEIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DAMPSEL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DAMPSEL_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # Every library is instrumented; the fuzz targets link libFuzzer itself.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)

if(DAMPSEL_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(DAMPSEL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(DAMPSEL_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
