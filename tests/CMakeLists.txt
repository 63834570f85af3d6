find_package(Catch2 2 REQUIRED)
include(Catch)

# One executable for the library's tests, one for the app layer's (scenes, reports, CLI).
file(GLOB QUENCH_LIB_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER QUENCH_LIB_TESTS EXCLUDE REGEX "/app_[^/]*_test\\.cpp$")
add_executable(quench_tests test_main.cpp ${QUENCH_LIB_TESTS})
target_link_libraries(quench_tests PRIVATE quench_lib Catch2::Catch2 quench_warnings)
# src/ for the private kernels the library tests check directly (law_kernel.hpp)
target_include_directories(quench_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/src)
catch_discover_tests(quench_tests)

file(GLOB QUENCH_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app_*_test.cpp)
if(QUENCH_APP_TESTS)
  add_executable(quench_app_tests test_main.cpp ${QUENCH_APP_TESTS})
  target_link_libraries(quench_app_tests PRIVATE quench_app Catch2::Catch2 quench_warnings)
  target_include_directories(quench_app_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(quench_app_tests PRIVATE QUENCH_BINARY="$<TARGET_FILE:quench>")
  add_dependencies(quench_app_tests quench)
  catch_discover_tests(quench_app_tests)
endif()

# Sweeps under mpirun write byte for byte what one process writes (only with MPI built in).
if(QUENCH_WITH_MPI AND TARGET quench)
  add_test(NAME mpi_sweep_matches_single_process
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_compare.sh $<TARGET_FILE:quench> ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi_sweep_matches_single_process PROPERTIES TIMEOUT 120)
endif()
