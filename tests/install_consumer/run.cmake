# ctest driver: install intact into a scratch prefix, then configure, build
# and run two consumer projects against that prefix only: one of the core
# alone (no deal.II, no Gmsh looked up) and one asking for the dealii and
# gmsh components.  Then the installed tools run from the prefix alone.
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "install failed")
endif()
function(consumer name)
  execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/${name} -B ${WORK_DIR}/${name}
                          -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                  RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "configuring the ${name} consumer failed")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/${name} RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "building the ${name} consumer failed")
  endif()
  foreach(program ${ARGN})
    execute_process(COMMAND ${WORK_DIR}/${name}/${program} ${WORK_DIR} RESULT_VARIABLE rc)
    if(rc)
      message(FATAL_ERROR "the consumer ${program} failed")
    endif()
  endforeach()
endfunction()
consumer(core consumer)
consumer(components consumer_dealii consumer_gmsh)
# The installed tools, from the prefix alone: an OFF input, then its own
# .msh output read back as input, which opens the installed Gmsh reader
# through the tool's run path (the release tools link the core statically).
foreach(name intact-mesh intact-check fsi-moving-interface)
  if(NOT EXISTS ${prefix}/bin/${name})
    message(FATAL_ERROR "${name} is not installed")
  endif()
endforeach()
set(tool ${prefix}/bin/intact-mesh)
execute_process(COMMAND ${tool} ${SOURCE_DIR}/../../meshes/twisted_tower.off -o ${WORK_DIR}/tower.msh -q
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the installed intact-mesh failed on twisted_tower.off (${rc})")
endif()
execute_process(COMMAND ${tool} ${WORK_DIR}/tower.msh -o ${WORK_DIR}/tower_again.msh -q
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "the installed intact-mesh failed to read its own .msh (${rc}): ${err}")
endif()
execute_process(COMMAND ${prefix}/bin/intact-check ${SOURCE_DIR}/../../meshes/twisted_tower.off ${WORK_DIR}/tower.msh
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "the installed intact-check failed (${rc})")
endif()
execute_process(COMMAND ${prefix}/bin/fsi-moving-interface --help RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(rc)
  message(FATAL_ERROR "the installed fsi-moving-interface does not start (${rc})")
endif()
