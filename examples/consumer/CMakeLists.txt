# A program of your own that uses quench as a library: install quench (cmake --install build
# --prefix PREFIX), then configure this with -DCMAKE_PREFIX_PATH=PREFIX. tests/install_consumer.sh
# does exactly that in the test suite.
cmake_minimum_required(VERSION 3.25)
project(quench_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(quench 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE quench::quench)
