cmake_minimum_required(VERSION 3.25)
project(silo VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SILO_WERROR "Treat warnings as errors" OFF)
option(SILO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(SILO_BUILD_TESTS "Build the test suite" ON)
option(SILO_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(SILO_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; tools/fuzz.sh)" OFF)
option(SILO_TSAN "Build with -fsanitize=thread (clang and LLVM's libomp; tools/tsan.sh)" OFF)
option(SILO_MPI "Build silo with MPI: mpirun -np P silo ensemble shares the runs (tools/mpi.sh)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)

# One interface target carries the warning flags and sanitizer options, so every
# module gets the same set and CI can make them errors in one place.
# -Wno-restrict: g++ 12 reports false positives inside std::string's operator+
# at -O2 and above (GCC bug 105329), which would fail -Werror on correct code.
add_library(silo_warnings INTERFACE)
target_compile_options(silo_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  $<$<BOOL:${SILO_WERROR}>:-Werror>)
if(SILO_SANITIZE)
  target_compile_options(silo_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  target_link_options(silo_warnings INTERFACE -fsanitize=address,undefined)
endif()
# The fuzz build instruments every module for libFuzzer's coverage; the
# harnesses link libFuzzer's main (tests/fuzz/CMakeLists.txt).
if(SILO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SILO_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(silo_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()
# ThreadSanitizer (tools/tsan.sh). TSan sees OpenMP's barriers, locks and
# reductions only through LLVM's libomp, whose OMPT interface loads Archer
# (libarcher.so) into a TSan-instrumented program; with GCC's libgomp, whose
# futex barriers TSan cannot see, it reports false races. So: clang, linking
# libomp. It excludes ASan (one sanitizer runtime a process).
if(SILO_TSAN)
  if(SILO_SANITIZE OR SILO_FUZZ)
    message(FATAL_ERROR "SILO_TSAN cannot be combined with SILO_SANITIZE or SILO_FUZZ (one sanitizer runtime)")
  endif()
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SILO_TSAN needs clang and LLVM's libomp (libgomp gives TSan false races): "
      "configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(NOT OpenMP_CXX_LIB_NAMES MATCHES "^(omp|iomp5)(;|$)")
    message(FATAL_ERROR "SILO_TSAN needs LLVM's libomp, but OpenMP links '${OpenMP_CXX_LIB_NAMES}' "
      "(libgomp gives TSan false races; Debian: libomp-14-dev)")
  endif()
  target_compile_options(silo_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(silo_warnings INTERFACE -fsanitize=thread)
endif()

add_subdirectory(src/common)
add_subdirectory(src/geometry)
add_subdirectory(src/material)
add_subdirectory(src/deposit)
add_subdirectory(src/reference)
add_subdirectory(src/ca)
add_subdirectory(src/dem)
add_subdirectory(src/element)
add_subdirectory(src/calibrate)
add_subdirectory(src/io)
add_subdirectory(src/peer)
add_subdirectory(src/cli)

if(SILO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
# The MPI build's own test (tools/mpi.sh): its silo on 2 and 3 ranks against
# one process, byte for byte.
if(SILO_MPI)
  enable_testing()
  add_test(NAME MpiEnsemble.RanksWriteASingleProcesssBytes
    COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/mpi_ensemble.sh $<TARGET_FILE:silo> ${MPIEXEC_EXECUTABLE})
endif()
if(SILO_BUILD_TESTS OR SILO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SILO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tools/bench)
endif()
