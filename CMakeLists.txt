# sph_omp: weakly compressible SPH for free-surface flow, parallel with OpenMP.
cmake_minimum_required(VERSION 3.20)
project(sph_omp LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -fno-math-errno: sqrt without errno (errno is never read); -fno-trapping-math: floating-point operations
# do not trap (no FP exceptions are enabled), so GCC may evaluate both sides of a select and if-convert
# the pair loops. Without it GCC 12 vectorises none of the term loops ("control flow in loop"). Unlike
# -ffast-math, neither allows reassociation.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -fno-math-errno -fno-trapping-math")

option(SPH_BUILD_TESTS "Build the CTest suite" ON)
# Every machine builds its own binary (the README's scripts), so tuning for the build machine is safe;
# switch it off to build a binary for another machine.
option(SPH_NATIVE "Compile with -march=native" ON)
if(SPH_NATIVE)
  add_compile_options(-march=native -mprefer-vector-width=512)
endif()

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(VTK REQUIRED COMPONENTS IOXML CommonCore CommonDataModel CommonMisc)
find_package(CLI11 REQUIRED)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)

add_subdirectory(neighbors)
add_subdirectory(solver)
add_subdirectory(io)
add_subdirectory(cases)
add_subdirectory(scripts/benchmark)

if(SPH_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
