# ctest driver: install intact into a scratch prefix, then configure, build
# and run the consumer project against that prefix only.
set(prefix ${WORK_DIR}/prefix)
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "configuring the consumer failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "building the consumer failed")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the consumer failed")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer_dealii RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "the deal.II consumer failed")
endif()
# The installed tool, from the prefix alone: an OFF input, then its own .msh
# output read back as input, which opens the installed Gmsh reader through
# the tool's run path (the release tools link the core statically).
set(tool ${prefix}/${CMAKE_INSTALL_BINDIR}/intact-mesh)
if(NOT EXISTS ${tool})
  set(tool ${prefix}/bin/intact-mesh)
endif()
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
