# One AMCL tracking run on a bundled real CARMEN log, as ctest runs it
# (examples/cli_tests.cmake): map_from_log builds the map from the log's
# corrected poses, amcl_log tracks with the raw odometry from the first
# pose, and the run fails unless its scores meet the limits.
#
#   cmake -DMAP_FROM_LOG=... -DAMCL_LOG=... -DLOG=file.log.gz -DWORK=dir
#         -DSEED=N -DMAX_RMS_M=0.10 -DMAX_RMS_DEG=2 -DMAX_OFF_PERCENT=0
#         -P real_log_tracking.cmake
cmake_minimum_required(VERSION 3.17)

file(MAKE_DIRECTORY "${WORK}")
get_filename_component(name "${LOG}" NAME_WE)
set(map "${WORK}/${name}.yaml")
if(NOT EXISTS "${map}")
  execute_process(COMMAND "${MAP_FROM_LOG}" --log "${LOG}" --resolution 0.05 --out "${map}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "map_from_log failed (${status}):\n${out}${err}")
  endif()
endif()
execute_process(COMMAND "${AMCL_LOG}" --log "${LOG}" --map "${map}" --seed ${SEED}
                        --out "${WORK}/${name}-${SEED}.csv"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "amcl_log failed (${status})")
endif()
if(NOT out MATCHES "odometry from raw ODOM lines")
  message(FATAL_ERROR "amcl_log did not take the raw ODOM lines")
endif()
if(NOT out MATCHES "RMS ([0-9.]+) m, ([0-9.]+) deg; max ([0-9.]+) m; final [0-9.]+ m; ([0-9.]+)% of lines")
  message(FATAL_ERROR "no score line in amcl_log's output")
endif()
set(rms_m ${CMAKE_MATCH_1})
set(rms_deg ${CMAKE_MATCH_2})
set(off ${CMAKE_MATCH_4})
if(rms_m GREATER MAX_RMS_M OR rms_deg GREATER MAX_RMS_DEG OR off GREATER MAX_OFF_PERCENT)
  message(FATAL_ERROR "${name} seed ${SEED}: RMS ${rms_m} m (limit ${MAX_RMS_M}), ${rms_deg} deg (limit "
                      "${MAX_RMS_DEG}), ${off}% of lines more than 0.5 m off (limit ${MAX_OFF_PERCENT})")
endif()
