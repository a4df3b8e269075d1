add_executable(bench_mesh bench_mesh.cpp)
target_link_libraries(bench_mesh PRIVATE zipit::zipit)
add_executable(bench_decompose bench_decompose.cpp)
target_link_libraries(bench_decompose PRIVATE zipit::zipit)
