# Catch2 is found by the top-level CMakeLists.txt (QUENCH_BUILD_TESTS).
include(Catch)

# One test program per layer, tests/<layer>/*_test.cpp, linked to that layer's target only: a test
# sees what the layer and the ones below it offer. tests/support/ holds the shared helpers and
# the main. The private headers of a layer (src/<layer>/*.hpp) are visible to its own tests.
add_library(quench_test_main OBJECT support/test_main.cpp)
target_link_libraries(quench_test_main PUBLIC Catch2::Catch2 quench_core)

function(quench_layer_tests layer target)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  set(exe quench_${layer}_tests)
  add_executable(${exe} ${sources} $<TARGET_OBJECTS:quench_test_main>)
  # GSL and Eigen: some tests compute their references with them (brute force, matrix exponentials)
  target_link_libraries(${exe} PRIVATE ${target} Catch2::Catch2 quench_warnings Eigen3::Eigen GSL::gsl ${ARGN})
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support ${PROJECT_SOURCE_DIR}/src/${layer})
  catch_discover_tests(${exe})
  add_dependencies(quench_suite ${exe})
  quench_unity(${exe})
endfunction()

quench_layer_tests(core quench_core)
quench_layer_tests(model quench_model)
quench_layer_tests(averaging quench_averaging)
# The integrator's tests use averaging's limit (an independent method) as one of their references.
quench_layer_tests(simulate quench_simulate quench_averaging)
quench_layer_tests(optimize quench_optimize)
quench_layer_tests(studies quench_studies)

if(TARGET quench_app)
  quench_layer_tests(app quench_app)
  # the studies layer's private encoders, checked against what the app writes
  target_include_directories(quench_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/studies)
  # the repository (README, problems/) the tests read; the program itself has no source path
  target_compile_definitions(quench_app_tests PRIVATE QUENCH_BINARY="$<TARGET_FILE:quench>"
                             QUENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(quench_app_tests quench)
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
  # QUENCH_BINARY: test_scene.py compares run_scene with what the program writes for the same scene
  set(QUENCH_PY_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python" PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
      "QUENCH_BINARY=$<TARGET_FILE:quench>")
  add_test(NAME python_pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_example_fig9a_and_optimum
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE}
                   -DSCRIPT=${PROJECT_SOURCE_DIR}/examples/python/fig9a_and_optimum.py
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/python_example_output
                   -DFILES=fig9a_map.png,fig9a_D_triangle.png,optimum_gmax_K8.png
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/python/run_example.cmake)
  add_test(NAME python_example_finite_rt_study
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python3_EXECUTABLE}
                   -DSCRIPT=${PROJECT_SOURCE_DIR}/examples/python/finite_rt_study.py
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/python_example_finite_rt_output
                   -DFILES=finite_rt_study.png
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/python/run_example.cmake)
  set_tests_properties(python_pytest python_example_fig9a_and_optimum python_example_finite_rt_study
                       PROPERTIES ENVIRONMENT "${QUENCH_PY_ENV}" TIMEOUT 300)
endif()

# The committed results/ stay under 5 MB (reduced output by default, docs/guide/results.md).
add_test(NAME results_size COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/results_size.sh ${PROJECT_SOURCE_DIR})

# The scene fuzzer (tests/fuzz/fuzz_scenes.py, docs/guide/errors.md): replays tests/fuzz/corpus/,
# then mutates the committed scenes and sampled files for seed 1 within a bounded budget (1500
# cases, about 140 s on 2 idle cores; at most 150 s of starting new ones). QUENCH_FUZZ_SEED, QUENCH_FUZZ_CASES and
# QUENCH_FUZZ_SECONDS in the environment make it another or a longer run (raise
# QUENCH_FUZZ_TIMEOUT, the ctest limit, with them); failing cases are shrunk into fuzz_found/.
set(QUENCH_FUZZ_TIMEOUT 420 CACHE STRING "ctest time limit (s) of the fuzz_scenes test")
if(TARGET quench AND Python3_EXECUTABLE)
  add_test(NAME fuzz_scenes
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_scenes.py $<TARGET_FILE:quench>
                   --found ${CMAKE_CURRENT_BINARY_DIR}/fuzz_found)
  set_tests_properties(fuzz_scenes PROPERTIES TIMEOUT ${QUENCH_FUZZ_TIMEOUT} LABELS fuzz)
endif()
