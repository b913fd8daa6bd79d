# One consumer build, run with cmake -P:
#   -DCONSUMER_SOURCE_DIR=<dir> -DWORK_DIR=<dir> -DPIDE_SOURCE_DIR=<repository> -DCONFIG=<plant.conf>
#   -DGAINS_GEN=<exe> -DHOST_SIM=<exe> -DGENERATOR=<name> -DMAKE_PROGRAM=<path> -DCXX_COMPILER=<path>
#   -DEXPECT=accepted|rejected
# accepted: configure and build succeed, verify ran and the consumer runs.
# rejected: configure succeeds, the build fails in the verification with
# host_sim's rejection, and the consumer is not linked.
cmake_minimum_required(VERSION 3.25)
file(REMOVE_RECURSE "${WORK_DIR}")

execute_process(
  COMMAND "${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}" -G "${GENERATOR}"
          "-DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
          "-DPIDE_SOURCE_DIR=${PIDE_SOURCE_DIR}" "-DCONSUMER_CONFIG=${CONFIG}"
          "-DPIDE_GAINS_GEN_EXECUTABLE=${GAINS_GEN}" "-DPIDE_HOST_SIM_EXECUTABLE=${HOST_SIM}"
  RESULT_VARIABLE configure_exit OUTPUT_VARIABLE configure_out ERROR_VARIABLE configure_err)
if(NOT configure_exit EQUAL 0)
  message(FATAL_ERROR "consumer configure failed (${configure_exit}):\n${configure_out}\n${configure_err}")
endif()
if(configure_out MATCHES "VERIFY skipped")
  message(FATAL_ERROR "VERIFY was skipped:\n${configure_out}")
endif()

execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}"
  RESULT_VARIABLE build_exit OUTPUT_VARIABLE build_out ERROR_VARIABLE build_err)
message(STATUS "build exit ${build_exit}\n${build_out}\n${build_err}")
set(stamp "${WORK_DIR}/consumer_gains_gains/verified.stamp")
set(header "${WORK_DIR}/consumer_gains_gains/include/consumer_gains.hpp")
file(GLOB consumer "${WORK_DIR}/consumer" "${WORK_DIR}/consumer.exe")
if(EXISTS "${WORK_DIR}/host_gains_gen")
  message(FATAL_ERROR "the consumer built its own gains_gen instead of using ${GAINS_GEN}")
endif()

if(EXPECT STREQUAL "accepted")
  if(NOT build_exit EQUAL 0)
    message(FATAL_ERROR "the consumer build failed")
  endif()
  if(NOT build_out MATCHES "growth_per_unit_time = [0-9.e-]+" OR NOT EXISTS "${stamp}" OR NOT EXISTS "${header}")
    message(FATAL_ERROR "the verification did not run (no growth line, stamp or header)")
  endif()
  execute_process(COMMAND "${consumer}" RESULT_VARIABLE run_exit OUTPUT_VARIABLE run_out)
  message(STATUS "consumer: exit ${run_exit}: ${run_out}")
  if(NOT run_exit EQUAL 0 OR NOT run_out MATCHES "^consumer: sensors 41, taps ")
    message(FATAL_ERROR "the consumer did not run as expected")
  endif()
elseif(EXPECT STREQUAL "rejected")
  if(build_exit EQUAL 0)
    message(FATAL_ERROR "the consumer build succeeded although verify should reject ${CONFIG}")
  endif()
  if(NOT build_out MATCHES "rejected: the sampled closed loop is not stable with margin")
    message(FATAL_ERROR "the build failed, but not with host_sim's rejection")
  endif()
  if(EXISTS "${stamp}" OR consumer)
    message(FATAL_ERROR "a rejected configuration left a verified stamp or a linked consumer")
  endif()
else()
  message(FATAL_ERROR "EXPECT must be accepted or rejected, not '${EXPECT}'")
endif()
