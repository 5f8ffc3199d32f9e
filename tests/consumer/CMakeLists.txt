# tests/consumer: a project outside mrsc that uses the installed package as a user's would:
# find_package(mrsc), link mrsc::mrsc, include <mrsc/...>. run-consumer.sh configures and builds it.
cmake_minimum_required(VERSION 3.25)
project(mrsc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mrsc 0.1 REQUIRED)
add_executable(p_success p_success.cpp)
target_link_libraries(p_success PRIVATE mrsc::mrsc)
