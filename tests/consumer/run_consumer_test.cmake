# cmake -P script: install the build tree's zipit into WORK_DIR/prefix, then configure, build and
# run tests/consumer against that installed package only.
foreach(var ZIPIT_BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR GENERATOR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_consumer_test.cmake needs -D${var}=...")
  endif()
endforeach()

file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "command failed (${rc}): ${ARGV}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

run(${CMAKE_COMMAND} --install ${ZIPIT_BUILD_DIR} --prefix ${prefix})
file(GLOB_RECURSE configs ${prefix}/*/zipitConfig.cmake)
if(NOT configs)
  message(FATAL_ERROR "install did not produce zipitConfig.cmake under ${prefix}")
endif()
run(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build -G ${GENERATOR}
    -DCMAKE_BUILD_TYPE=${BUILD_TYPE} -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
foreach(program consumer consumer_param consumer_ribbon_unfold)
  run(${WORK_DIR}/build/${program})
endforeach()
