find_package(benchmark QUIET)
# Accuracy/speed studies are plain executables printing their ratios; microbenchmarks use
# Google Benchmark when it is installed.
file(GLOB QUENCH_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${QUENCH_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE quench_lib quench_warnings)
endforeach()
