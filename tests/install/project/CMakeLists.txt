# A tiny outside project built against an installed porca (tests/install/install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(porca_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(porca REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE porca::planners)
