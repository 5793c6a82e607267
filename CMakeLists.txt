cmake_minimum_required(VERSION 3.18)
project(sph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Every dependency comes from Debian's packages (scripts/setup installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(fmt REQUIRED)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
find_package(Catch2 2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(READLINE REQUIRED IMPORTED_TARGET readline)
# MPI domain decomposition (README, Running on several ranks): on where MPI is installed; a
# build without it runs one rank and needs no MPI at all.
find_package(MPI COMPONENTS CXX QUIET)
option(SPH_MPI "Build with MPI domain decomposition (mpirun -np N sph)" ${MPI_CXX_FOUND})
if(SPH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "SPH_MPI is on, but no MPI for C++ was found (apt-get install libopenmpi-dev)")
endif()
message(STATUS "sph: MPI domain decomposition ${SPH_MPI}")

add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false positives in std::string concatenation (GCC PR 105329).
  add_compile_options(-Wno-restrict)
else()
  # Clang (sanitizer and fuzzing builds) reports each `omp simd` loop it leaves scalar.
  add_compile_options(-Wno-pass-failed)
endif()
# The pair loop is written for the vectoriser: let it use the whole instruction set of the
# machine that builds it and a square root without errno. Turn SPH_NATIVE off to build a
# binary for other machines.
# -fno-trapping-math for the pair loop: its masked lanes compute terms whose result a select
# discards, and without AVX-512's masked arithmetic GCC vectorises that only when it may assume
# that floating-point operations do not trap (sph never enables FP traps; non-finite values
# are caught by the run checks). On an AVX2 machine the loop stays scalar without it.
set(SPH_PAIR_LOOP_OPTIONS -fno-trapping-math)
option(SPH_NATIVE "Optimise for the building machine's CPU (-march=native)" ON)
if(SPH_NATIVE)
  add_compile_options(-march=native)
  # GCC's tuning prefers 256-bit vectors; the pair loop is faster in full 512-bit AVX-512
  # vectors where the machine has them (README, Performance).
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag("-march=native -mprefer-vector-width=512" SPH_HAS_512_BIT_PREFERENCE)
  if(SPH_HAS_512_BIT_PREFERENCE)
    list(APPEND SPH_PAIR_LOOP_OPTIONS -mprefer-vector-width=512)
  endif()
endif()
add_compile_options(-fno-math-errno)

# SPH_FUZZ=ON (Clang only, implies SPH_SANITIZE): everything is also instrumented for
# libFuzzer, and the target sph_fuzz runs the interpreter on its inputs (scripts/fuzz).
option(SPH_FUZZ "Build the libFuzzer target sph_fuzz (Clang)" OFF)
if(SPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SPH_FUZZ needs Clang (CMAKE_CXX_COMPILER=clang++-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# SPH_SANITIZE=ON: AddressSanitizer and UndefinedBehaviorSanitizer for every target (the
# test suite's second build in scripts/test); any report ends the process with an error.
option(SPH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
# The pair loop is instrumented too (its files then take about three times as long to
# compile); OFF leaves them uninstrumented, for a quicker sanitizer build of the rest.
option(SPH_SANITIZE_PAIR_LOOP "Instrument the pair loop too in sanitizer builds" ON)
# -O1 (after the build type's -O3) and -g1 (line tables, enough for the reports' stack traces)
# compile in about 0.55 of the time of -O3 -g; the pair loop keeps -O3.
# Position-dependent executables (-no-pie): an instrumented test binary holds three million
# relative relocations, which the loader applied at each of the suite's few hundred process
# starts (0.46 s each, 0.20 s without them).
if(SPH_SANITIZE OR SPH_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g1 -fno-pie)
  add_link_options(-fsanitize=address,undefined -no-pie)
  list(APPEND SPH_PAIR_LOOP_OPTIONS -O3)
  if(NOT SPH_SANITIZE_PAIR_LOOP)
    list(APPEND SPH_PAIR_LOOP_OPTIONS -fno-sanitize=all)
  endif()
endif()
# The pair loop: one file per kernel and dimension, each instantiating it for the compiled
# combinations of terms and the generic loop (pair_loop.h), and its dispatcher.
file(GLOB SPH_PAIR_LOOP_SOURCES CONFIGURE_DEPENDS src/sph/pair_loop_*.cpp)
set_source_files_properties(src/sph/force_loop.cpp ${SPH_PAIR_LOOP_SOURCES}
                            PROPERTIES COMPILE_OPTIONS "${SPH_PAIR_LOOP_OPTIONS}")

# Static and object libraries do not wait for the libraries they use to be built, so that
# make -j2 keeps both cores busy across targets (the executables still link last).
set(CMAKE_OPTIMIZE_DEPENDENCIES ON)

# The engine and shell as a library: everything under src/ but main.cpp. The pair loop's files
# come first, so that the others fill the second core while they compile.
file(GLOB_RECURSE SPH_ENGINE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER SPH_ENGINE_SOURCES EXCLUDE REGEX ".*/src/app/main\\.cpp$")
list(REMOVE_ITEM SPH_ENGINE_SOURCES ${SPH_PAIR_LOOP_SOURCES})
# One communicator implementation: over MPI, or the one-rank one.
if(SPH_MPI)
  list(FILTER SPH_ENGINE_SOURCES EXCLUDE REGEX ".*/src/core/communicator_serial\\.cpp$")
else()
  list(FILTER SPH_ENGINE_SOURCES EXCLUDE REGEX ".*/src/core/communicator_mpi\\.cpp$")
endif()
add_library(sph_engine STATIC ${SPH_PAIR_LOOP_SOURCES} ${SPH_ENGINE_SOURCES})
target_include_directories(sph_engine PUBLIC src)
# Precompiled headers: most of each file's compile time is parsing the same standard, fmt and
# Eigen headers (and Catch2's in the tests). The pair loop's files have options of their own.
target_precompile_headers(sph_engine PRIVATE <algorithm> <array> <cmath> <cstdint> <memory>
                          <optional> <string> <string_view> <vector> <Eigen/Core> <fmt/format.h>)
set_source_files_properties(src/sph/force_loop.cpp ${SPH_PAIR_LOOP_SOURCES}
                            PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_link_libraries(sph_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt
                                        PkgConfig::READLINE ${VTK_LIBRARIES})
if(SPH_MPI)
  target_link_libraries(sph_engine PUBLIC MPI::MPI_CXX)
  target_compile_definitions(sph_engine PUBLIC SPH_MPI=1)
endif()

# The commands: words -> typed parameters -> engine state; one registry lists them all.
file(GLOB SPH_COMMAND_SOURCES CONFIGURE_DEPENDS commands/*.cpp)
add_library(sph_commands STATIC ${SPH_COMMAND_SOURCES})
target_include_directories(sph_commands PUBLIC .)
target_link_libraries(sph_commands PUBLIC sph_engine)
# Most commands reach the whole engine state through app/session.h, Eigen included: parsing
# it once here instead of in each file halves the commands' compile time.
target_precompile_headers(sph_commands PRIVATE <Eigen/Core> <fmt/format.h> commands/commands.h
                          src/app/session.h src/shell/args.h)

add_executable(sph src/app/main.cpp)
target_link_libraries(sph PRIVATE sph_commands)
set_target_properties(sph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Tests: one Catch2 binary; ctest sees every test case.
enable_testing()
file(GLOB_RECURSE SPH_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
list(FILTER SPH_TEST_SOURCES EXCLUDE REGEX ".*/tests/fuzz/fuzz_target\\.cpp$")
# The test files as an object library, so that they compile alongside the engine's.
add_library(sph_test_objects OBJECT ${SPH_TEST_SOURCES})
target_link_libraries(sph_test_objects PUBLIC sph_commands Catch2::Catch2)
target_include_directories(sph_test_objects PRIVATE tests)
# The tests' own code is set-up and checks; the engine they drive keeps the build's -O3. -O1
# compiles them in four fifths of the time, and in sanitizer builds -O0 in about half (there
# the commands too, which parse words once per line: the engine under them keeps -O1).
if(SPH_SANITIZE OR SPH_FUZZ)
  target_compile_options(sph_test_objects PRIVATE -O0)
  target_compile_options(sph_commands PRIVATE -O0)
else()
  target_compile_options(sph_test_objects PRIVATE -O1)
endif()
target_precompile_headers(sph_test_objects PRIVATE <catch2/catch.hpp> <cmath> <filesystem> <fstream>
                          <sstream> <vector> <Eigen/Core> <fmt/format.h> commands/commands.h
                          src/app/session.h src/shell/interpreter.h)
# Catch2's main needs CATCH_CONFIG_MAIN before its header. It is the test framework's own
# code, which needs neither speed nor sanitizers: so it compiles in about half the time.
set(SPH_TEST_MAIN_OPTIONS -O0)
if(SPH_SANITIZE OR SPH_FUZZ)
  list(APPEND SPH_TEST_MAIN_OPTIONS -fno-sanitize=all)
endif()
set_source_files_properties(tests/main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON
                                                      COMPILE_OPTIONS "${SPH_TEST_MAIN_OPTIONS}")
target_compile_definitions(sph_test_objects PRIVATE SPH_BINARY="$<TARGET_FILE:sph>"
                                                    SPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_executable(sph_tests)
target_link_libraries(sph_tests PRIVATE sph_test_objects)
add_dependencies(sph_tests sph)
include(Catch)
# ctest -j2 runs two test processes on two cores: one OpenMP thread each, or they oversubscribe
# the machine 10-20x (tests of threading set their own thread count).
# A test that prints "SKIPPED:" (the MPI tests of a build without MPI) is reported as skipped.
catch_discover_tests(sph_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                     PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 SKIP_REGULAR_EXPRESSION "SKIPPED:")

if(SPH_FUZZ)
  add_executable(sph_fuzz tests/fuzz/fuzz_target.cpp tests/fuzz/fuzz_one_input.cpp)
  target_include_directories(sph_fuzz PRIVATE tests)
  target_link_libraries(sph_fuzz PRIVATE sph_commands)
  target_link_options(sph_fuzz PRIVATE -fsanitize=fuzzer)
  set_target_properties(sph_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
