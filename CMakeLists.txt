cmake_minimum_required(VERSION 3.25)
project(myodyn VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(MYODYN_BUILD_TESTS "Build the test suite" ON)
option(MYODYN_BUILD_BENCH "Build the Google Benchmark programs" ON)
# libFuzzer target on the deck reader (fuzz/, scripts/fuzz.sh): on by default only with clang.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(MYODYN_FUZZ_DEFAULT ON)
else()
  set(MYODYN_FUZZ_DEFAULT OFF)
endif()
option(MYODYN_BUILD_FUZZ "Build the libFuzzer target on the deck reader (clang only)" ${MYODYN_FUZZ_DEFAULT})

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(ZLIB REQUIRED)
# Gmsh (libgmsh-dev) ships no CMake package: find the library and header directly.
find_library(GMSH_LIBRARY NAMES gmsh REQUIRED)
find_path(GMSH_INCLUDE_DIR NAMES gmsh.h REQUIRED)

set(MYODYN_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)

file(GLOB_RECURSE MYODYN_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(myodyn_lib STATIC ${MYODYN_SOURCES})
target_include_directories(myodyn_lib PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_compile_options(myodyn_lib PRIVATE ${MYODYN_WARNINGS})
# No fused multiply-add contraction (GCC contracts a * b + c in C++ whenever the target has FMA,
# -std=c++20 or not): the two-lane element kernels (src/material/lanes.hpp) rely on a lane rounding
# exactly as the one-element code does, and results should not change with -march.
target_compile_options(myodyn_lib PUBLIC -ffp-contract=off)
target_compile_definitions(myodyn_lib PUBLIC MYODYN_VERSION="${PROJECT_VERSION}"
                           MYODYN_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
target_include_directories(myodyn_lib SYSTEM PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(myodyn_lib PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
                      ${GMSH_LIBRARY} ZLIB::ZLIB)

add_executable(myodyn apps/myodyn.cpp apps/build_study_commands.cpp)
target_compile_options(myodyn PRIVATE ${MYODYN_WARNINGS})
target_link_libraries(myodyn PRIVATE myodyn_lib CLI11::CLI11)

if(MYODYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MYODYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MYODYN_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
