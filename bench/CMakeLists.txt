find_package(benchmark QUIET)
# Accuracy/speed studies are plain executables printing their ratios; microbenchmarks use
# Google Benchmark when it is installed.
file(GLOB QUENCH_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
list(FILTER QUENCH_BENCHES EXCLUDE REGEX "/micro_[^/]*\\.cpp$")
foreach(src ${QUENCH_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE quench_studies quench_warnings GSL::gsl)
endforeach()

# Microbenchmarks: one binary, build/bench/micro_bench, and `cmake --build build --target
# micro` to run it. Built only when Google Benchmark (Debian: libbenchmark-dev) is found.
if(benchmark_FOUND)
  add_executable(micro_bench micro_bench.cpp)
  target_link_libraries(micro_bench PRIVATE quench_studies quench_warnings benchmark::benchmark)
  add_custom_target(micro COMMAND micro_bench DEPENDS micro_bench USES_TERMINAL
                    COMMENT "Microbenchmarks: evaluator, optimizer, integrator (ratios against in-process baselines)")
else()
  message(STATUS "Google Benchmark not found: bench/micro_bench.cpp is not built (apt install libbenchmark-dev)")
endif()
