# Compiler settings shared by every zipit target.
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# CGAL-heavy translation units are slow to compile; ccache makes rebuilds cheap.
find_program(ZIPIT_CCACHE ccache)
if(ZIPIT_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${ZIPIT_CCACHE})
endif()

# Sanitized builds report undefined behaviour and carry on, so that tests/sanitizers.supp can
# silence findings inside third-party headers; run them with UBSAN_OPTIONS=halt_on_error=1 (as
# scripts/test-sanitizers.sh does) so that every other finding fails the run.
if(ZIPIT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

function(zipit_target_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  endif()
endfunction()

# Nearly every source includes CGAL's Surface_mesh and Eigen, and parsing them is about half of
# each translation unit's compile time (measured on the sanitizer build: mesh_io.cpp 33 s -> 19 s,
# constraints.cpp 22 s -> 10 s). The library modules share one precompiled header; an executable
# with many sources builds its own (executables are not position-independent, so they cannot
# reuse the library's). The headers never change the code: a source still includes what it uses,
# and a build without them (-DZIPIT_PRECOMPILE_HEADERS=OFF, or an installed zipit) is the same.
option(ZIPIT_PRECOMPILE_HEADERS "Precompile the CGAL and Eigen headers most sources include" ON)
set(ZIPIT_PRECOMPILED_HEADERS
  <CGAL/Exact_predicates_inexact_constructions_kernel.h> <CGAL/Surface_mesh.h>
  <Eigen/Core> <Eigen/Sparse>
  <algorithm> <functional> <map> <memory> <string> <unordered_map> <vector>)
if(ZIPIT_PRECOMPILE_HEADERS AND ZIPIT_CCACHE AND CMAKE_CXX_COMPILER_LAUNCHER STREQUAL ZIPIT_CCACHE)
  # ccache caches compiles that use a precompiled header only with this sloppiness.
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${ZIPIT_CCACHE})
endif()

# zipit_precompile_headers(target [REUSE_FROM other]): the shared header list for target.
function(zipit_precompile_headers target)
  cmake_parse_arguments(ARG "" "REUSE_FROM" "" ${ARGN})
  if(NOT ZIPIT_PRECOMPILE_HEADERS)
    return()
  endif()
  if(ARG_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${ARG_REUSE_FROM})
  else()
    target_precompile_headers(${target} PRIVATE ${ZIPIT_PRECOMPILED_HEADERS})
  endif()
endfunction()
