# A downstream project: finds the installed graspkit and computes a mesh's volume.
cmake_minimum_required(VERSION 3.18)
project(graspkit_consumer LANGUAGES CXX)
find_package(graspkit 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE graspkit::graspkit)
