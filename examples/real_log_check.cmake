# One AMCL run on a bundled real CARMEN log, as ctest runs it
# (examples/cli_tests.cmake): map_from_log builds the map from the log's
# corrected poses, amcl_log localises with the raw odometry, and the run
# fails unless its scores meet the limits.
#
#   cmake -DMAP_FROM_LOG=... -DAMCL_LOG=... -DLOG=file.log.gz -DWORK=dir -DSEED=N
#         -DMODE=track   -DMAX_RMS_M=0.10 -DMAX_RMS_DEG=2 -DMAX_OFF_PERCENT=0
#         -DMODE=global  -DMAX_SETTLE_M=30      (from particles over all free space)
#         -DMODE=kidnap  -DMAX_RECOVER_M=20     (carried 5 m after 100 m of travel)
#         -P real_log_check.cmake
cmake_minimum_required(VERSION 3.17)

file(MAKE_DIRECTORY "${WORK}")
get_filename_component(name "${LOG}" NAME_WE)
set(map "${WORK}/${name}.yaml")
execute_process(COMMAND "${MAP_FROM_LOG}" --log "${LOG}" --resolution 0.05 --out "${map}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "map_from_log failed (${status}):\n${out}${err}")
endif()
set(extra "")
if(MODE STREQUAL "global")
  set(extra --global)
elseif(MODE STREQUAL "kidnap")
  set(extra --kidnap-after 100 --kidnap-distance 5)
elseif(NOT MODE STREQUAL "track")
  message(FATAL_ERROR "MODE must be track, global or kidnap")
endif()
execute_process(COMMAND "${AMCL_LOG}" --log "${LOG}" --map "${map}" --seed ${SEED} ${extra}
                        --out "${WORK}/${name}-${MODE}-${SEED}.csv"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT status EQUAL 0)
  message(FATAL_ERROR "amcl_log failed (${status})")
endif()
if(NOT out MATCHES "odometry from raw ODOM lines")
  message(FATAL_ERROR "amcl_log did not take the raw ODOM lines")
endif()

if(MODE STREQUAL "track")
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
elseif(MODE STREQUAL "global")
  if(NOT out MATCHES "within 0.5 m for good after ([0-9.]+) m of travel")
    message(FATAL_ERROR "${name} seed ${SEED}: the global start never settled within 0.5 m")
  endif()
  if(CMAKE_MATCH_1 GREATER MAX_SETTLE_M)
    message(FATAL_ERROR "${name} seed ${SEED}: settled after ${CMAKE_MATCH_1} m (limit ${MAX_SETTLE_M})")
  endif()
else()
  if(NOT out MATCHES "kidnapped to line [0-9]+ after [0-9.]+ m; within 0.5 m for good after ([0-9.]+) m")
    message(FATAL_ERROR "${name} seed ${SEED}: never found again after the kidnapping")
  endif()
  if(CMAKE_MATCH_1 GREATER MAX_RECOVER_M)
    message(FATAL_ERROR "${name} seed ${SEED}: found again after ${CMAKE_MATCH_1} m (limit ${MAX_RECOVER_M})")
  endif()
endif()
