add_executable(example_mesh_info mesh_info.cpp)
target_link_libraries(example_mesh_info PRIVATE zipit::zipit)

add_executable(example_parameterize_mesh parameterize_mesh.cpp)
target_link_libraries(example_parameterize_mesh PRIVATE zipit::zipit)

if(ZIPIT_BUILD_TESTS)
  # The examples run as tests: mesh_info must report the T's topology, parameterize_mesh exits
  # non-zero when a triangle flipped or the solver did not converge.
  add_test(NAME example_mesh_info COMMAND example_mesh_info)
  set_tests_properties(example_mesh_info PROPERTIES PASS_REGULAR_EXPRESSION "boundary_loops 3\ngenus 0")
  add_test(NAME example_parameterize_mesh COMMAND example_parameterize_mesh)
endif()

foreach(example spiral_on_tube t_shape_end_to_end own_ribbon readme_sample flatten_disk)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE zipit::zipit)
  if(ZIPIT_BUILD_TESTS)
    # Each exits non-zero when the property it prints does not hold.
    add_test(NAME example_${example} COMMAND example_${example})
  endif()
endforeach()

# The stages after the parameterization on a caller's own charts: links zipit::unfold only, so it
# also proves those modules compose without decompose, param or the pipeline.
add_executable(example_tube_atlas tube_atlas.cpp)
target_link_libraries(example_tube_atlas PRIVATE zipit::unfold)
if(ZIPIT_BUILD_TESTS)
  add_test(NAME example_tube_atlas COMMAND example_tube_atlas)
endif()

if(ZIPIT_BUILD_TESTS)
  # The README's library sample is examples/readme_sample.cpp: fail when the two drift apart.
  add_test(NAME readme_sample_in_readme
           COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                   -DSAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/readme_sample.cpp
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_sample.cmake)
  set_tests_properties(example_readme_sample PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
