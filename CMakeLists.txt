cmake_minimum_required(VERSION 3.25)
project(quench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(QUENCH_BUILD_TESTS "Build the Catch2 test suite" ON)
option(QUENCH_BUILD_BENCH "Build benchmarks and accuracy studies" ON)

# --- dependencies: Debian packages only (scripts/setup.sh installs them) ---
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(GSL REQUIRED)
find_package(NLopt REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(tomlplusplus REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
# Optional: sweeps across processes under mpirun/srun (src/app/distributed.cpp). The library
# never needs it; without MPI the same binary runs every sweep in one process.
find_package(MPI COMPONENTS CXX QUIET)
option(QUENCH_WITH_MPI "Distribute sweeps over MPI ranks (needs MPI, e.g. libopenmpi-dev)" ${MPI_CXX_FOUND})
if(QUENCH_WITH_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "QUENCH_WITH_MPI is ON but no MPI was found: install libopenmpi-dev openmpi-bin (scripts/setup.sh does)")
endif()
message(STATUS "quench: MPI sweeps ${QUENCH_WITH_MPI}")

# Strict warnings for the project's own targets only.
add_library(quench_warnings INTERFACE)
target_compile_options(quench_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)

configure_file(include/quench/version.hpp.in ${CMAKE_BINARY_DIR}/generated/quench/version.hpp @ONLY)

# --- the library: numerics only, no I/O ---
file(GLOB QUENCH_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(quench_lib STATIC ${QUENCH_LIB_SOURCES})
target_include_directories(quench_lib PUBLIC
  ${CMAKE_SOURCE_DIR}/include ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(quench_lib PUBLIC Eigen3::Eigen GSL::gsl NLopt::nlopt PkgConfig::IPOPT Threads::Threads
  PRIVATE quench_warnings)

# --- the app layer: scenes, reports, plots (does I/O) ---
file(GLOB QUENCH_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
if(QUENCH_APP_SOURCES)
add_library(quench_app STATIC ${QUENCH_APP_SOURCES})
target_include_directories(quench_app PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(quench_app PUBLIC quench_lib tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json PRIVATE quench_warnings)
target_compile_definitions(quench_app PUBLIC QUENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(QUENCH_WITH_MPI)
  target_link_libraries(quench_app PUBLIC MPI::MPI_CXX)
  target_compile_definitions(quench_app PRIVATE QUENCH_WITH_MPI=1)
endif()

# --- the command-line program ---
file(GLOB QUENCH_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(quench ${QUENCH_CLI_SOURCES})
target_link_libraries(quench PRIVATE quench_app CLI11::CLI11 quench_warnings)
endif()

if(QUENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
