# A program outside navd that uses its filter alone, as a vehicle integrator
# would: find_package(navd) on an install tree, link navd::filter.
cmake_minimum_required(VERSION 3.25)
project(navd_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(navd 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE navd::filter)
