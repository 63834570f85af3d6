cmake_minimum_required(VERSION 3.25)
project(quench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# As a subproject (add_subdirectory(quench)) only the library and the CLI are built by default.
# At top level the tests are AUTO: built when Catch2 is found (`bash scripts/setup.sh` installs
# what the program needs only, `--tests` adds Catch2 and asks for ON).
set(quench_tests_default OFF)
if(PROJECT_IS_TOP_LEVEL)
  set(quench_tests_default AUTO)
endif()
set(QUENCH_BUILD_TESTS ${quench_tests_default} CACHE STRING "Build the Catch2 test suite: AUTO (when Catch2 is found), ON or OFF")
set_property(CACHE QUENCH_BUILD_TESTS PROPERTY STRINGS AUTO ON OFF)
option(QUENCH_BUILD_BENCH "Build benchmarks and accuracy studies" ${PROJECT_IS_TOP_LEVEL})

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

# Build time (docs/architecture.md, "The build"). Most of a clean build is code generation at -O3
# of what every source instantiates again (the standard library, Eigen, the JSON and TOML parsers,
# Catch2, pybind11, the scene key tables), not parsing. With one translation unit per target
# (unity build) that code is generated once per target instead of once per source: every library
# layer, the app, the program, each test program and the Python module. Two sources of one target
# must then not define the same name in an anonymous namespace ("redefinition of ... {anonymous}::x"
# names the pair), and a using-directive at file scope reaches the sources after it.
# -DQUENCH_UNITY_BUILD=OFF compiles each source alone: an edit then rebuilds that source, not its
# whole target, and a missing #include that an earlier source of the unit supplied shows up.
# (Precompiled headers were measured on top of this and saved nothing: a target is one unit.)
option(QUENCH_UNITY_BUILD "Compile each target (layer, app, program, test program, Python module) as one translation unit" ON)
# quench_unity(targets...): one translation unit per target
function(quench_unity)
  if(QUENCH_UNITY_BUILD)
    set_target_properties(${ARGN} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
endfunction()

# before any target: the install include path below needs CMAKE_INSTALL_INCLUDEDIR set on the
# first configure too (it is a cache variable, so a second configure hid its absence)
include(GNUInstallDirs)

configure_file(include/quench/core/version.hpp.in ${PROJECT_BINARY_DIR}/generated/quench/core/version.hpp @ONLY)

# The app is defined first, its sources below: Ninja starts the compilations that are ready in the
# order their targets are defined, and all are ready at once (none waits for a library it links to
# be archived). The app's unit is one of the two longest (with src/simulate/simulate.cpp), so it
# runs beside the library's units instead of alone at the end of a clean build.
file(GLOB QUENCH_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/app/*.cpp ${PROJECT_SOURCE_DIR}/src/app/sections/*.cpp)
if(QUENCH_APP_SOURCES)
  add_library(quench_app STATIC)
endif()

# --- the library: one static library per layer, numerics only, no I/O ---
# A layer's public headers are include/quench/<layer>/, its sources src/<layer>/, its tests
# tests/<layer>/. A target's include root exposes its own layer's headers only
# (build/layers/<layer>/quench/<layer> links to include/quench/<layer>); the root is PUBLIC, so it
# reaches the layers that link this one and never those below. A lower layer that includes a
# higher one's header therefore fails to compile: the link lines are the allowed arrows.
# Third-party libraries are PRIVATE (no public header includes one); a static library still
# needs them at link time, so CMake exports them as link-only and quenchConfig.cmake finds them.
function(quench_layer layer)
  cmake_parse_arguments(LAYER "" "" "USES;PRIVATE_LIBS" ${ARGN})
  set(target quench_${layer})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${layer}/*.cpp)
  add_library(${target} STATIC ${sources})
  add_library(quench::${layer} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer} OUTPUT_NAME quench_${layer}
                        POSITION_INDEPENDENT_CODE ON)
  set(root ${PROJECT_BINARY_DIR}/layers/${layer})
  file(MAKE_DIRECTORY ${root}/quench)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/include/quench/${layer} ${root}/quench/${layer} SYMBOLIC)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${root}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${LAYER_USES} PRIVATE ${LAYER_PRIVATE_LIBS}
                        $<BUILD_INTERFACE:Eigen3::Eigen> $<BUILD_INTERFACE:quench_warnings>)
endfunction()

# core: quadrature, roots, parallel loops, errors, the enum vocabulary
quench_layer(core PRIVATE_LIBS GSL::gsl Threads::Threads)
target_include_directories(quench_core PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>)
# model: waveforms and friction laws
quench_layer(model USES quench_core PRIVATE_LIBS GSL::gsl)
# averaging: effective friction, stability of steady sliding, thresholds
quench_layer(averaging USES quench_model PRIVATE_LIBS GSL::gsl)
# simulate: the event-driven integrator, observers, Floquet, verdicts, basin sampling, and the
# independent reference integrator (reference.cpp: __float128 through libquadmath, part of g++)
quench_layer(simulate USES quench_model PRIVATE_LIBS Threads::Threads quadmath)
# optimize: objectives on averaging and, at finite R_T, on the periodic orbit (simulate); the NLopt
# and Ipopt back-ends, certificates, Pareto, robust
quench_layer(optimize USES quench_averaging quench_simulate PRIVATE_LIBS GSL::gsl NLopt::nlopt PkgConfig::IPOPT)
# studies: compositions of the layers above (scenes as plain structs, each section's job,
# averaging checked by simulation, accuracy studies); still no I/O
quench_layer(studies USES quench_simulate quench_optimize PRIVATE_LIBS GSL::gsl Threads::Threads)

# quench::quench: the numerical library as one target (every layer below studies)
add_library(quench_lib INTERFACE)
add_library(quench::quench ALIAS quench_lib)
set_target_properties(quench_lib PROPERTIES EXPORT_NAME quench)
target_link_libraries(quench_lib INTERFACE quench_core quench_model quench_averaging quench_simulate quench_optimize)
set(QUENCH_LAYER_TARGETS quench_core quench_model quench_averaging quench_simulate quench_optimize quench_studies)
quench_unity(${QUENCH_LAYER_TARGETS})
# The integrator's instantiations (src/simulate/simulate.cpp: one per right-hand side and stepper,
# minutes of -O3) share little with the layer's other sources; compiled on their own they run
# beside the rest of the build instead of lengthening the layer's unit.
set_source_files_properties(src/simulate/simulate.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)

# --- the app layer: scene files, reports, plots (does I/O) ---
if(QUENCH_APP_SOURCES)
target_sources(quench_app PRIVATE ${QUENCH_APP_SOURCES})
set_target_properties(quench_app PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module too
# app's headers are private to the program (src/app/, included as "app/x.hpp")
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/layers/app)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/src/app ${PROJECT_BINARY_DIR}/layers/app/app SYMBOLIC)
target_include_directories(quench_app PUBLIC ${PROJECT_BINARY_DIR}/layers/app)
target_link_libraries(quench_app PUBLIC quench_studies tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json PRIVATE quench_warnings Eigen3::Eigen)
if(QUENCH_WITH_MPI)
  target_link_libraries(quench_app PUBLIC MPI::MPI_CXX)
  target_compile_definitions(quench_app PRIVATE QUENCH_WITH_MPI=1)
endif()

# --- the command-line program ---
file(GLOB QUENCH_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(quench ${QUENCH_CLI_SOURCES})
target_link_libraries(quench PRIVATE quench_app CLI11::CLI11 quench_warnings)
quench_unity(quench_app quench)
endif()

# --- the Python module (src/python/, pybind11): on when pybind11 and Python's headers are found ---
# The interpreter: Debian's /usr/bin/python3 when it exists and none was named. It is the one
# Debian's python3-numpy, -matplotlib, -pytest and -pybind11 install into; a pyenv or venv
# python3 first in PATH (which FindPython would pick) lacks them, and the tests run on this one.
# Cached, so scripts/setup.sh finds the same interpreter for its quench.pth.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the quench module and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 CONFIG QUIET)  # after Python3: pybind11 then uses that interpreter
endif()
# AUTO (the default) is decided again at every configure, so installing pybind11 after a first
# configure turns the module on; an option() would have cached that first OFF.
set(QUENCH_BUILD_PYTHON AUTO CACHE STRING "Build the Python module into build/python/: AUTO (when pybind11 and Python3 headers are found), ON or OFF")
set_property(CACHE QUENCH_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
if(QUENCH_BUILD_PYTHON STREQUAL "AUTO")
  if(Python3_FOUND AND pybind11_FOUND)
    set(QUENCH_PYTHON ON)
  else()
    set(QUENCH_PYTHON OFF)
    message(STATUS "quench: Python module off (needs python3-dev and pybind11-dev; scripts/setup.sh installs them)")
  endif()
elseif(QUENCH_BUILD_PYTHON)
  set(QUENCH_PYTHON ON)
  if(NOT (Python3_FOUND AND pybind11_FOUND))
    message(FATAL_ERROR "QUENCH_BUILD_PYTHON is ON but Python3 Development.Module or pybind11 was not found")
  endif()
else()
  set(QUENCH_PYTHON OFF)
endif()
if(QUENCH_PYTHON)
  message(STATUS "quench: Python module with ${Python3_EXECUTABLE} (${Python3_VERSION})")
  add_subdirectory(src/python)
endif()

# --- install: headers, the library, quenchConfig.cmake (find_package(quench) -> quench::quench) ---
include(CMakePackageConfigHelpers)
install(TARGETS quench_lib ${QUENCH_LAYER_TARGETS} EXPORT quenchTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/quench DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(FILES ${PROJECT_BINARY_DIR}/generated/quench/core/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/quench/core)
install(EXPORT quenchTargets NAMESPACE quench:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quench)
configure_package_config_file(cmake/quenchConfig.cmake.in ${PROJECT_BINARY_DIR}/quenchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quench)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/quenchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/quenchConfig.cmake ${PROJECT_BINARY_DIR}/quenchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/quench)
if(TARGET quench)
  install(TARGETS quench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# quench_suite: everything the test suite runs (the test programs, the program, the Python module),
# not the benchmarks; `bash scripts/setup.sh --tests` builds it, `cmake --build build` builds all.
add_custom_target(quench_suite)
if(TARGET quench)
  add_dependencies(quench_suite quench)
endif()
if(TARGET quench_python)
  add_dependencies(quench_suite quench_python)
endif()
if(QUENCH_BUILD_TESTS STREQUAL "AUTO")
  find_package(Catch2 2 QUIET)
  set(QUENCH_TESTS ${Catch2_FOUND})
  if(NOT Catch2_FOUND)
    message(STATUS "quench: tests off (need catch2; bash scripts/setup.sh --tests installs it)")
  endif()
elseif(QUENCH_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  set(QUENCH_TESTS ON)
else()
  set(QUENCH_TESTS OFF)
endif()
if(QUENCH_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
