add_executable(example_mesh_info mesh_info.cpp)
target_link_libraries(example_mesh_info PRIVATE zipit::zipit)
