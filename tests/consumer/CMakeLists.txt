# A downstream project, as a library user would write it.
cmake_minimum_required(VERSION 3.16)
project(zipit_consumer LANGUAGES CXX)
find_package(zipit 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE zipit::zipit)
