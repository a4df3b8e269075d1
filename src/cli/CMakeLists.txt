find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(Threads REQUIRED)

add_executable(zipit_cli main.cpp report.cpp pieces_report.cpp staged_output.cpp output_manifest.cpp maker_outputs.cpp
               interrupt.cpp make_warnings.cpp viewer_output.cpp)
set_target_properties(zipit_cli PROPERTIES OUTPUT_NAME zipit RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(zipit_cli PRIVATE zipit::zipit zipit_openmp_hook CLI11::CLI11 nlohmann_json::nlohmann_json
                      Threads::Threads)
zipit_target_warnings(zipit_cli)
zipit_precompile_headers(zipit_cli)
# `zipit --version` prints the CMake project's version.
target_compile_definitions(zipit_cli PRIVATE ZIPIT_VERSION="${PROJECT_VERSION}")
if(TARGET zipit_pdf)
  target_link_libraries(zipit_cli PRIVATE zipit::pdf)
  target_compile_definitions(zipit_cli PRIVATE ZIPIT_HAVE_PDF)
endif()
