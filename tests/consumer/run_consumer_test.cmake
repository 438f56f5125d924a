# Installs the build tree's graspkit into a scratch prefix, builds the consumer against it and runs it.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc)
  message(FATAL_ERROR "consumer configure failed:\n${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(rc)
  message(FATAL_ERROR "consumer build failed:\n${out}")
endif()
# The hands and robots the package installed, not the source tree's.
set(ENV{GRASPKIT_HANDS} ${WORK_DIR}/prefix/share/graspkit/hands)
set(ENV{GRASPKIT_ROBOTS} ${WORK_DIR}/prefix/share/graspkit/robots)
execute_process(COMMAND ${WORK_DIR}/build/consumer ${DATA}/ycb_021_bleach_cleanser.obj RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE out)
if(rc)
  message(FATAL_ERROR "consumer run failed (${rc}):\n${out}")
endif()
message(STATUS "consumer: ${out}")
