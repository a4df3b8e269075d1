find_package(Catch2 2 REQUIRED)
include(Catch)

add_executable(zipit_tests
  main.cpp
  test_mesh_build.cpp
  test_mesh_io.cpp
  test_topology.cpp
  test_eigen_adapters.cpp
  test_shapes.cpp
  test_cgal_meshes.cpp
  test_labels.cpp
  test_segmentation_view.cpp
  test_decomposition.cpp
  test_auto_decompose.cpp
  test_open_loops.cpp
  test_fill_holes.cpp
  test_edge_cuts.cpp
  test_cli.cpp
  test_parameterization.cpp
  test_optimizer.cpp
  test_atlas.cpp
  test_param_view.cpp
  test_cli_param.cpp
  test_cut_plan.cpp
  test_preview.cpp
  test_spiral.cpp
  test_curve_smoothing.cpp
  test_ribbon.cpp
  test_ribbon_fills.cpp
  test_unfold.cpp
  test_zipper_metrics.cpp
  test_sewability.cpp
  test_label_layout.cpp
  test_fabrication.cpp
  test_cli_make.cpp
  test_cli_catalogue.cpp
  test_cli_signals.cpp
  test_threads.cpp
  test_pipeline.cpp
  test_budget.cpp
  test_simplify.cpp
  test_option_sweep.cpp
  test_allocator.cpp
  test_openmp_inline.cpp
  test_sewing_guide.cpp
  test_tape_strip.cpp
  test_cli_outputs.cpp
  test_repair.cpp
  test_remesh.cpp
  test_up_axis.cpp
  test_cli_surprises.cpp
)
target_link_libraries(zipit_tests PRIVATE zipit::zipit zipit_openmp_hook Catch2::Catch2)
target_compile_definitions(zipit_tests PRIVATE ZIPIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
zipit_target_warnings(zipit_tests)
zipit_precompile_headers(zipit_tests)
if(TARGET zipit_pdf) # plans.pdf read back with poppler (pdfinfo, pdftoppm)
  target_sources(zipit_tests PRIVATE test_plan_pdf.cpp)
  target_link_libraries(zipit_tests PRIVATE zipit::pdf)
endif()
if(TARGET zipit_cli)
  target_compile_definitions(zipit_tests PRIVATE ZIPIT_CLI_PATH="$<TARGET_FILE:zipit_cli>")
  add_dependencies(zipit_tests zipit_cli)
  find_package(nlohmann_json 3.9 REQUIRED) # the CLI tests read report.json
  target_link_libraries(zipit_tests PRIVATE nlohmann_json::nlohmann_json)
  target_sources(zipit_tests PRIVATE test_viewer_page.cpp) # reads the page's JSON back
endif()

# Real meshes from Debian's libcgal-demo, cached outside the source tree. The fetch runs as a
# ctest fixture so plain `ctest` works; tests that need the meshes skip with a message when the
# package cannot be had.
if(DEFINED ENV{ZIPIT_DATA_DIR})
  set(ZIPIT_DATA_DIR_DEFAULT $ENV{ZIPIT_DATA_DIR})
else()
  set(ZIPIT_DATA_DIR_DEFAULT $ENV{HOME}/.cache/zipit/cgal-meshes)
endif()
set(ZIPIT_DATA_DIR ${ZIPIT_DATA_DIR_DEFAULT} CACHE PATH "Where the CGAL test meshes are cached")
add_test(NAME fetch_cgal_meshes
         COMMAND ${CMAKE_COMMAND} -E env ZIPIT_DATA_DIR=${ZIPIT_DATA_DIR}
                 bash ${PROJECT_SOURCE_DIR}/scripts/fetch-test-data.sh --optional)
set_tests_properties(fetch_cgal_meshes PROPERTIES FIXTURES_SETUP cgal_meshes)

catch_discover_tests(zipit_tests
  PROPERTIES ENVIRONMENT "ZIPIT_DATA_DIR=${ZIPIT_DATA_DIR}" FIXTURES_REQUIRED cgal_meshes)

# Installs zipit into a scratch prefix and builds a tiny outside project against the installed
# package with find_package(zipit), then runs it.
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND}
           -DZIPIT_BUILD_DIR=${PROJECT_BINARY_DIR}
           -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
           -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
           -DGENERATOR=${CMAKE_GENERATOR}
           -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 900)

# No module includes a module its CMake target does not link, and no header cycle.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME include_layering
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_includes.py ${PROJECT_SOURCE_DIR})

# zipit make writes exactly the reference bytes on the T, the torus and cow --auto 6 (hashes in
# tests/reference/make_reference.sha256; a change that alters outputs on purpose updates them
# with `make_reference.py build/bin/zipit --update` and says why).
if(TARGET zipit_cli)
  add_test(NAME make_reference
           COMMAND ${CMAKE_COMMAND} -E env ZIPIT_DATA_DIR=${ZIPIT_DATA_DIR}
                   ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/reference/make_reference.py $<TARGET_FILE:zipit_cli>)
  set_tests_properties(make_reference PROPERTIES FIXTURES_REQUIRED cgal_meshes TIMEOUT 300)
endif()

# viewer.html in a real browser (headless Chromium over the DevTools pipe): no console error, the
# canvas not blank, the zip slider at 0.5 shows about half the ribbon, select(3) highlights P3 in
# both views. Fails with a message where Chromium is missing (scripts/install-deps.sh installs it).
if(TARGET zipit_cli)
  add_test(NAME viewer_browser
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_browser_test.py
                   $<TARGET_FILE:zipit_cli> ${PROJECT_SOURCE_DIR}/data/t_shape.off
                   ${PROJECT_SOURCE_DIR}/data/t_shape.labels ${CMAKE_CURRENT_BINARY_DIR}/viewer-out)
  set_tests_properties(viewer_browser PROPERTIES TIMEOUT 120)
endif()
