# The Python module `quench` (pybind11): bindings of quench_lib and of the studies layer's convergence study, built into build/python/.
file(GLOB QUENCH_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no LTO or stripping, which would cost minutes on a small machine for nothing a
# research module needs.
pybind11_add_module(quench_python MODULE NO_EXTRAS ${QUENCH_PY_SOURCES})
set_target_properties(quench_python PROPERTIES OUTPUT_NAME quench
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
# pybind11 and Python come in through imported targets, so their headers are SYSTEM includes and
# the strict warnings apply to the binding code only.
# quench_app: run_scene parses, runs and writes scenes as the program does.
target_link_libraries(quench_python PRIVATE quench_app quench_studies quench_lib quench_warnings)
# run_scene looks a relative scene path up in the source tree too (a build folder may lie elsewhere)
target_compile_definitions(quench_python PRIVATE QUENCH_PROJECT_DIR="${PROJECT_SOURCE_DIR}")
# GCC 12 reports a -Wnull-dereference inside pybind11 2.10's numpy.h (multi_array_iterator, used
# by py::vectorize) once it is inlined here, which SYSTEM does not silence: a false positive in
# pybind11's code (the strides vector is never empty there), so that one check is off for these
# sources. A source option comes after quench_warnings' -Wnull-dereference on the command line (a
# target option would come before it); a source with options of its own is left out of a unity
# build, so with one the option goes on the generated unit instead.
if(QUENCH_UNITY_BUILD)
  quench_unity(quench_python)
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/quench_python.dir/Unity/unity_0_cxx.cxx
                              PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
else()
  set_source_files_properties(${QUENCH_PY_SOURCES} PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
endif()
