cmake_minimum_required(VERSION 3.16)
project(zipit VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Zippable ribbons: cut plans for a single ribbon that zips up into a shape")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ZIPIT_BUILD_CLI "Build the zipit command-line program" ON)
option(ZIPIT_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(ZIPIT_BUILD_EXAMPLES "Build the example programs" ${PROJECT_IS_TOP_LEVEL})
option(ZIPIT_BUILD_BENCHMARKS "Build the benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(ZIPIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(cmake/ZipitCompiler.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)

add_library(zipit
  src/error.cpp
  src/allocator.cpp
  src/atomic_file.cpp
  src/mesh_build.cpp
  src/mesh_io.cpp
  src/eigen_adapters.cpp
  src/topology.cpp
  src/shapes.cpp
  src/labels.cpp
  src/segmentation_view.cpp
  src/decomposition.cpp
  src/auto_decompose.cpp
  src/constraints.cpp
  src/symmetric_dirichlet.cpp
  src/parameterization.cpp
  src/openmp_inline.cpp
  src/param_view.cpp
  src/cut_plan.cpp
  src/preview.cpp
  src/uv_locator.cpp
  src/spiral.cpp
  src/ribbon.cpp
  src/unfold.cpp
  src/fabrication.cpp
  src/pipeline.cpp
)
add_library(zipit::zipit ALIAS zipit)
target_compile_features(zipit PUBLIC cxx_std_17)
set_target_properties(zipit PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON
                                       EXPORT_NAME zipit VERSION ${PROJECT_VERSION})
target_include_directories(zipit PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(zipit PUBLIC Eigen3::Eigen CGAL::CGAL)

# SuiteSparse CHOLMOD, when found, factorizes the parameterization's Hessians faster than
# Eigen's simplicial LDLT; the report says which one ran.
option(ZIPIT_WITH_CHOLMOD "Use SuiteSparse CHOLMOD for sparse Cholesky when found" ON)
if(ZIPIT_WITH_CHOLMOD)
  find_path(ZIPIT_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(ZIPIT_CHOLMOD_LIBRARY cholmod)
  if(ZIPIT_CHOLMOD_INCLUDE_DIR AND ZIPIT_CHOLMOD_LIBRARY)
    message(STATUS "zipit: using CHOLMOD (${ZIPIT_CHOLMOD_LIBRARY})")
    target_compile_definitions(zipit PRIVATE ZIPIT_HAVE_CHOLMOD)
    target_include_directories(zipit PRIVATE ${ZIPIT_CHOLMOD_INCLUDE_DIR})
    target_link_libraries(zipit PRIVATE ${ZIPIT_CHOLMOD_LIBRARY} ${CMAKE_DL_LIBS})
    # UMFPACK (same SuiteSparse package) for the start's unsymmetric mean value systems.
    find_library(ZIPIT_UMFPACK_LIBRARY umfpack)
    if(ZIPIT_UMFPACK_LIBRARY)
      target_compile_definitions(zipit PRIVATE ZIPIT_HAVE_UMFPACK)
      target_link_libraries(zipit PRIVATE ${ZIPIT_UMFPACK_LIBRARY})
    endif()
    # Debian's CHOLMOD opens an OpenMP region (and with it a futex system call) for every
    # supernode; zipit runs those regions as plain calls while it factorizes (openmp_inline.cpp,
    # glibc only).
    option(ZIPIT_INLINE_OPENMP_REGIONS "Run CHOLMOD's OpenMP regions inline on the calling thread" ON)
    if(ZIPIT_INLINE_OPENMP_REGIONS)
      target_compile_definitions(zipit PRIVATE ZIPIT_INLINE_OPENMP_REGIONS)
    endif()
  else()
    message(STATUS "zipit: CHOLMOD not found, using Eigen's SimplicialLDLT")
  endif()
endif()
zipit_target_warnings(zipit)

if(ZIPIT_BUILD_CLI)
  add_subdirectory(src/cli)
endif()
if(ZIPIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ZIPIT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(ZIPIT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(cmake/ZipitInstall.cmake)
