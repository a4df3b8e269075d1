# Downstream projects, as library users would write them: one links everything, the others
# single stages, to show each module's target carries what it needs.
cmake_minimum_required(VERSION 3.16)
project(zipit_consumer LANGUAGES CXX)
find_package(zipit 0.1 CONFIG REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE zipit::zipit)

add_executable(consumer_param param_only.cpp)
target_link_libraries(consumer_param PRIVATE zipit::param)

add_executable(consumer_ribbon_unfold ribbon_unfold_only.cpp)
target_link_libraries(consumer_ribbon_unfold PRIVATE zipit::ribbon zipit::unfold)
