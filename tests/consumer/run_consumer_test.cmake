# Installs the build tree's graspkit into a scratch prefix, builds the examples against it and runs them with the
# hands and robots the package installed (not the source tree's).
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
                        -DEXAMPLES_DIR=${EXAMPLES_DIR}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc)
  message(FATAL_ERROR "consumer configure failed:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc)
  message(FATAL_ERROR "consumer build failed:\n${out}")
endif()
set(ENV{GRASPKIT_HANDS} ${WORK_DIR}/prefix/share/graspkit/hands)
set(ENV{GRASPKIT_ROBOTS} ${WORK_DIR}/prefix/share/graspkit/robots)
foreach(run "plan_grasp;${DATA}/ycb_021_bleach_cleanser.obj" "decompose_and_split;${DATA}/ycb_006_mustard_bottle.obj"
            "contact_quality" "handover")
  list(POP_FRONT run example)
  execute_process(COMMAND ${WORK_DIR}/build/${example} ${run} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
  if(rc)
    message(FATAL_ERROR "${example} failed (${rc}):\n${out}")
  endif()
  message(STATUS "${example}:\n${out}")
endforeach()
