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

# One library per stage (docs/architecture.md): each links only the stages below it, and
# zipit::zipit (the pipeline) links them all. The include folders mirror the targets.
function(zipit_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(zipit_${name} ${ARG_SOURCES})
  add_library(zipit::${name} ALIAS zipit_${name})
  target_compile_features(zipit_${name} PUBLIC cxx_std_17)
  set_target_properties(zipit_${name} PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON
                        EXPORT_NAME ${name} OUTPUT_NAME zipit_${name} VERSION ${PROJECT_VERSION})
  target_include_directories(zipit_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(zipit_${name} PUBLIC ${ARG_DEPENDS})
  zipit_target_warnings(zipit_${name})
  if(name STREQUAL "mesh")  # the first module; every other module depends on it
    zipit_precompile_headers(zipit_mesh)
  else()
    zipit_precompile_headers(zipit_${name} REUSE_FROM zipit_mesh)
  endif()
  set_property(GLOBAL APPEND PROPERTY ZIPIT_MODULES zipit_${name})
endfunction()

zipit_module(mesh DEPENDS Eigen3::Eigen CGAL::CGAL SOURCES
  src/mesh/error.cpp src/mesh/allocator.cpp src/mesh/atomic_file.cpp src/mesh/mesh_build.cpp
  src/mesh/mesh_io.cpp src/mesh/input_file.cpp src/mesh/text_lines.cpp src/mesh/read_off.cpp
  src/mesh/read_obj.cpp src/mesh/read_ply.cpp src/mesh/read_stl.cpp src/mesh/eigen_adapters.cpp src/mesh/topology.cpp src/mesh/shapes.cpp
  src/mesh/simplify.cpp src/mesh/triangulate_polygon.cpp src/mesh/repair.cpp src/mesh/remesh.cpp
  src/mesh/up_axis.cpp src/mesh/fill_holes.cpp)
zipit_module(decompose DEPENDS zipit::mesh SOURCES
  src/decompose/labels.cpp src/decompose/segmentation_view.cpp src/decompose/decomposition.cpp
  src/decompose/auto_decompose.cpp src/decompose/interface_copies.cpp
  src/decompose/edge_cuts.cpp src/decompose/shape_extremities.cpp src/decompose/surface_decomposition.cpp
  src/decompose/open_loops.cpp)
# The checked hand-off from the parameterization to the later stages (needs only the mesh, so
# a caller's own charts go straight to the spiral).
zipit_module(atlas DEPENDS zipit::mesh SOURCES
  src/atlas/cylinder_atlas.cpp)
zipit_module(param DEPENDS zipit::decompose zipit::atlas SOURCES
  src/param/constraints.cpp src/param/symmetric_dirichlet.cpp src/param/symmetric_dirichlet_problem.cpp
  src/param/suitesparse_lock.cpp src/param/sparse_cholesky.cpp src/param/reduced_hessian.cpp
  src/param/solver_options.cpp src/param/symmetric_dirichlet_solver.cpp src/param/initial_parameterization.cpp
  src/param/parameterization.cpp src/param/openmp_inline.cpp src/param/cylinder_atlas_from_param.cpp)
zipit_module(spiral DEPENDS zipit::atlas SOURCES
  src/spiral/uv_locator.cpp src/spiral/height_warp.cpp src/spiral/spiral_options.cpp
  src/spiral/spiral.cpp src/spiral/curve_smoothing.cpp)
zipit_module(ribbon DEPENDS zipit::spiral SOURCES
  src/ribbon/ribbon.cpp src/ribbon/ribbon_boundary.cpp src/ribbon/polygon_fill.cpp
  src/ribbon/outline_flips.cpp)
zipit_module(unfold DEPENDS zipit::ribbon SOURCES
  src/unfold/bed_fit.cpp src/unfold/flat_piece.cpp src/unfold/piece_growth.cpp src/unfold/nesting.cpp src/unfold/unfold.cpp)
# plan's pictures share the decomposition's colours and SVG text helpers.
zipit_module(plan DEPENDS zipit::unfold zipit::decompose SOURCES
  src/plan/param_view.cpp src/plan/cut_plan.cpp src/plan/preview.cpp src/plan/fabrication.cpp
  src/plan/zipper_metrics.cpp src/plan/sewing_guide.cpp src/plan/tape_strip.cpp src/plan/sewability.cpp
  src/plan/label_layout.cpp src/plan/sheet_furniture.cpp src/plan/viewer_page.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_template.cpp)
# viewer.html's template stays an editable HTML/JS file; the build embeds it as a string.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_template.cpp
  COMMAND ${CMAKE_COMMAND} -DINPUT=${PROJECT_SOURCE_DIR}/src/plan/viewer/viewer.html
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_template.cpp -DNAME=viewer_template_text
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/src/plan/viewer/viewer.html ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding src/plan/viewer/viewer.html")

# plans.pdf (zipit::pdf) needs cairo; without it zipit builds, and `make` writes no PDF.
option(ZIPIT_WITH_PDF "Build zipit::pdf (plans.pdf) when cairo is found" ON)
find_package(PkgConfig QUIET)
if(ZIPIT_WITH_PDF AND PkgConfig_FOUND)
  pkg_check_modules(ZIPIT_CAIRO QUIET cairo)
endif()
if(ZIPIT_CAIRO_FOUND)
  message(STATUS "zipit: cairo ${ZIPIT_CAIRO_VERSION} found, building zipit::pdf")
  zipit_module(pdf DEPENDS zipit::plan SOURCES
    src/pdf/plan_pdf.cpp)
  # Plain library paths, not an imported target, so the installed package needs no pkg-config.
  target_include_directories(zipit_pdf PRIVATE ${ZIPIT_CAIRO_INCLUDE_DIRS})
  target_link_libraries(zipit_pdf PRIVATE ${ZIPIT_CAIRO_LINK_LIBRARIES})
else()
  message(STATUS "zipit: cairo not found (Debian libcairo2-dev): no zipit::pdf, `make` writes no plans.pdf")
endif()

# zipit::zipit: the whole method behind one call (pipeline.hpp), and every stage with it.
add_library(zipit src/pipeline/pipeline.cpp src/pipeline/budget.cpp src/pipeline/finite_output.cpp
  src/pipeline/option_ranges.cpp src/pipeline/intake_remesh.cpp)
add_library(zipit::zipit ALIAS zipit)
target_compile_features(zipit PUBLIC cxx_std_17)
set_target_properties(zipit PROPERTIES CXX_EXTENSIONS OFF POSITION_INDEPENDENT_CODE ON
                                       EXPORT_NAME zipit VERSION ${PROJECT_VERSION})
target_include_directories(zipit PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(zipit PUBLIC zipit::plan zipit::param)
zipit_precompile_headers(zipit REUSE_FROM zipit_mesh)
zipit_target_warnings(zipit)

# SuiteSparse CHOLMOD, when found, factorizes the parameterization's Hessians faster than
# Eigen's simplicial LDLT; the report says which one ran.
option(ZIPIT_WITH_CHOLMOD "Use SuiteSparse CHOLMOD for sparse Cholesky when found" ON)
if(ZIPIT_WITH_CHOLMOD)
  find_path(ZIPIT_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
  find_library(ZIPIT_CHOLMOD_LIBRARY cholmod)
  if(ZIPIT_CHOLMOD_INCLUDE_DIR AND ZIPIT_CHOLMOD_LIBRARY)
    message(STATUS "zipit: using CHOLMOD (${ZIPIT_CHOLMOD_LIBRARY})")
    target_compile_definitions(zipit_param PRIVATE ZIPIT_HAVE_CHOLMOD)
    target_include_directories(zipit_param PRIVATE ${ZIPIT_CHOLMOD_INCLUDE_DIR})
    target_link_libraries(zipit_param PRIVATE ${ZIPIT_CHOLMOD_LIBRARY} ${CMAKE_DL_LIBS})
    # SuiteSparse_config, whose allocator zipit points at huge pages (suitesparse_lock.cpp).
    find_library(ZIPIT_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
    if(ZIPIT_SUITESPARSECONFIG_LIBRARY)
      target_compile_definitions(zipit_param PRIVATE ZIPIT_HAVE_SUITESPARSE_CONFIG)
      target_link_libraries(zipit_param PRIVATE ${ZIPIT_SUITESPARSECONFIG_LIBRARY})
    endif()
    # UMFPACK (same SuiteSparse package) for the start's unsymmetric mean value systems.
    find_library(ZIPIT_UMFPACK_LIBRARY umfpack)
    if(ZIPIT_UMFPACK_LIBRARY)
      target_compile_definitions(zipit_param PRIVATE ZIPIT_HAVE_UMFPACK)
      target_link_libraries(zipit_param PRIVATE ${ZIPIT_UMFPACK_LIBRARY})
    endif()
  else()
    message(STATUS "zipit: CHOLMOD not found, using Eigen's SimplicialLDLT")
  endif()
endif()

# Debian's CHOLMOD opens an OpenMP region (and with it a futex system call) for every
# supernode. zipit's own programs (the CLI, tests, benchmarks) link zipit_openmp_hook, which
# runs those regions as plain calls while zipit factorizes (glibc only). The installed
# libraries never contain it: a library must not redefine its host's GOMP_parallel.
option(ZIPIT_INLINE_OPENMP_REGIONS "zipit's own programs run CHOLMOD's OpenMP regions inline" ON)
add_library(zipit_openmp_hook OBJECT src/param/openmp_inline_hook.cpp)
target_link_libraries(zipit_openmp_hook PRIVATE zipit::param ${CMAKE_DL_LIBS})
if(ZIPIT_INLINE_OPENMP_REGIONS AND ZIPIT_CHOLMOD_LIBRARY)
  target_compile_definitions(zipit_openmp_hook PRIVATE ZIPIT_INLINE_OPENMP_REGIONS)
endif()
zipit_target_warnings(zipit_openmp_hook)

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
