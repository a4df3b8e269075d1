# libFuzzer harnesses, a project of their own so they build with clang without the rest:
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
# scripts/fuzz.sh does that and runs each for a bounded time.
cmake_minimum_required(VERSION 3.16)
project(zipit_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzzers need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
find_package(CLI11 CONFIG QUIET)

set(root ${CMAKE_CURRENT_SOURCE_DIR}/..)
function(zipit_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${root}/include)
  target_link_libraries(${name} PRIVATE CGAL::CGAL Eigen3::Eigen)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

set(text_input ${root}/src/mesh/error.cpp ${root}/src/mesh/atomic_file.cpp ${root}/src/mesh/input_file.cpp
    ${root}/src/mesh/text_lines.cpp)
zipit_fuzzer(fuzz_labels ${root}/src/decompose/labels.cpp ${text_input})
zipit_fuzzer(fuzz_mesh ${root}/src/mesh/mesh_io.cpp ${root}/src/mesh/mesh_build.cpp ${root}/src/mesh/read_off.cpp
             ${root}/src/mesh/read_obj.cpp ${root}/src/mesh/read_ply.cpp ${root}/src/mesh/read_stl.cpp
             ${root}/src/mesh/triangulate_polygon.cpp ${text_input})
# Most of fuzz_mesh's sources include Surface_mesh; parsing it once roughly halves their build.
target_precompile_headers(fuzz_mesh PRIVATE
  <CGAL/Exact_predicates_inexact_constructions_kernel.h> <CGAL/Surface_mesh.h> <Eigen/Core> <string> <vector>)
zipit_fuzzer(fuzz_cli_options ${root}/src/mesh/error.cpp ${root}/src/pipeline/option_ranges.cpp)
if(TARGET CLI11::CLI11)
  target_link_libraries(fuzz_cli_options PRIVATE CLI11::CLI11)
endif()
