find_package(Catch2 2 REQUIRED)
include(Catch)

# One executable for the library's tests, one for the app layer's (scenes, reports, CLI).
file(GLOB QUENCH_LIB_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER QUENCH_LIB_TESTS EXCLUDE REGEX "/app_[^/]*_test\\.cpp$")
add_executable(quench_tests test_main.cpp ${QUENCH_LIB_TESTS})
# GSL and Eigen: some tests compute their references with them (brute force, matrix exponentials)
target_link_libraries(quench_tests PRIVATE quench_lib Catch2::Catch2 quench_warnings Eigen3::Eigen GSL::gsl)
# src/ for the private kernels the library tests check directly (law_kernel.hpp)
target_include_directories(quench_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
catch_discover_tests(quench_tests)

file(GLOB QUENCH_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app_*_test.cpp)
if(QUENCH_APP_TESTS)
  add_executable(quench_app_tests test_main.cpp ${QUENCH_APP_TESTS})
  target_link_libraries(quench_app_tests PRIVATE quench_app Catch2::Catch2 quench_warnings)
  target_include_directories(quench_app_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # the repository (README, problems/) the tests read; the program itself has no source path
  target_compile_definitions(quench_app_tests PRIVATE QUENCH_BINARY="$<TARGET_FILE:quench>"
                             QUENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(quench_app_tests quench)
  catch_discover_tests(quench_app_tests)
endif()

# Sweeps under mpirun write byte for byte what one process writes (only with MPI built in).
if(QUENCH_WITH_MPI AND TARGET quench)
  add_test(NAME mpi_sweep_matches_single_process
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_compare.sh $<TARGET_FILE:quench> ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi_sweep_matches_single_process PROPERTIES TIMEOUT 120)
endif()

# The installed package works for a program of one's own (examples/consumer/, find_package(quench)).
add_test(NAME install_and_build_consumer
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install_and_build_consumer PROPERTIES TIMEOUT 300)

# The Python module's tests (tests/python/, pytest) and its example, on the module in
# build/python/ and the interpreter it was built for. No bytecode or pytest cache is written into
# the source tree.
if(TARGET quench_python)
  set(QUENCH_PY_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python" PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg)
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_example_fig9a_and_optimum
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE}
                   -DSCRIPT=${PROJECT_SOURCE_DIR}/examples/python/fig9a_and_optimum.py
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/python_example_output
                   -DFILES=fig9a_map.png,fig9a_D_triangle.png,optimum_gmax_K8.png
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/python/run_example.cmake)
  set_tests_properties(python_pytest python_example_fig9a_and_optimum PROPERTIES ENVIRONMENT "${QUENCH_PY_ENV}" TIMEOUT 300)
endif()

# The committed results/ stay under 5 MB (reduced output by default, README "Results").
add_test(NAME results_size COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/results_size.sh ${PROJECT_SOURCE_DIR})
