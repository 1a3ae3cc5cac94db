# The driver of the examples' command-line tests (examples/cli_tests.cmake),
# run as a script in one of two modes:
#
#   cmake -DMODE=inputs -DOUT=DIR -DDATA=tests/data -P cli_check.cmake
#     writes the small bad inputs (and their good twins) into DIR.
#   cmake -DEXPECT_EXIT=N [-DSTDERR_MATCHES=RE] [-DSTDERR_LINES=N]
#         [-DSTDOUT_NOT_MATCHES=RE] -P cli_check.cmake -- PROGRAM ARGS...
#     runs PROGRAM and fails unless it exits with exactly N, its stderr
#     matches RE and has at most STDERR_LINES lines, and its stdout does not
#     match STDOUT_NOT_MATCHES.
cmake_minimum_required(VERSION 3.17)  # `cmake -P script -- args`

# ---------------------------------------------------------------- inputs

# Little-endian float32 bytes, none of them zero (CMake strings hold no NUL).
function(_cli_float out value)
  if(value STREQUAL "1.1")
    string(ASCII 205 204 140 63 bytes)
  elseif(value STREQUAL "-1.1")
    string(ASCII 205 204 140 191 bytes)
  elseif(value STREQUAL "2.2")
    string(ASCII 205 204 12 64 bytes)
  elseif(value STREQUAL "0.3")
    string(ASCII 154 153 153 62 bytes)
  else()
    message(FATAL_ERROR "_cli_float: no bytes for ${value}")
  endif()
  set(${out} "${bytes}" PARENT_SCOPE)
endfunction()

function(_cli_floats path)
  set(bytes "")
  foreach(value IN LISTS ARGN)
    _cli_float(b ${value})
    string(APPEND bytes "${b}")
  endforeach()
  file(WRITE "${path}" "${bytes}")
endfunction()

# 579 samples at 10 Hz of a barometer standing still, noise of a few Pa:
# in Pa with seconds, in hPa, with millisecond timestamps, and none at all.
function(_cli_pressure_files out)
  set(pa "time_s,pressure_pa\n")
  set(hpa "time_s,pressure_hpa\n")
  set(ms "time_ms,pressure_pa\n")
  foreach(i RANGE 578)
    math(EXPR s "${i} / 10")
    math(EXPR tenth "${i} % 10")
    math(EXPR p "101285 + (${i} * 7) % 5")
    math(EXPR p_hpa "${p} / 100")
    math(EXPR p_cents "${p} % 100")
    math(EXPR t_ms "1700000000000 + ${i} * 100")
    string(APPEND pa "${s}.${tenth},${p}\n")
    string(APPEND hpa "${s}.${tenth},${p_hpa}.${p_cents}\n")
    string(APPEND ms "${t_ms},${p}\n")
  endforeach()
  file(WRITE "${out}/pressure_pa.csv" "${pa}")
  file(WRITE "${out}/pressure_hpa.csv" "${hpa}")
  file(WRITE "${out}/pressure_ms.csv" "${ms}")
  file(WRITE "${out}/pressure_empty.csv" "time_s,pressure_pa\n")
  # 100 Hz of a phone lying still, gravity in, timestamps in milliseconds.
  set(acc "time_ms,acc_z_mps2\n")
  foreach(i RANGE 599)
    math(EXPR t_ms "1700000000000 + ${i} * 10")
    math(EXPR wiggle "${i} % 3")
    string(APPEND acc "${t_ms},9.8${wiggle}\n")
  endforeach()
  file(WRITE "${out}/acc_ms.csv" "${acc}")
endfunction()

# A 6 m x 4 m room around a sensor 0.4 m above the floor, as an ascii PCD
# of `unit` (a suffix: "e-3" for metres, "" for millimetres).
function(_cli_room_pcd path unit)
  set(points "")
  set(n 0)
  foreach(z -300 0 300)
    foreach(y RANGE -2000 2000 500)
      string(APPEND points "-3000${unit} ${y}${unit} ${z}${unit}\n3000${unit} ${y}${unit} ${z}${unit}\n")
      math(EXPR n "${n} + 2")
    endforeach()
    foreach(x RANGE -3000 3000 500)
      string(APPEND points "${x}${unit} -2000${unit} ${z}${unit}\n${x}${unit} 2000${unit} ${z}${unit}\n")
      math(EXPR n "${n} + 2")
    endforeach()
  endforeach()
  foreach(x RANGE -2500 2500 500)
    foreach(y RANGE -1500 1500 500)
      string(APPEND points "${x}${unit} ${y}${unit} -400${unit}\n")
      math(EXPR n "${n} + 1")
    endforeach()
  endforeach()
  file(WRITE "${path}" "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                       "WIDTH ${n}\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS ${n}\nDATA ascii\n${points}")
endfunction()

# The first 150 FLASER lines of the bundled MIT CSAIL log; the same with the
# odometry of every tenth line NaN, of every line NaN, and with every laser
# pose NaN; and an empty log.
function(_cli_carmen_logs out data)
  file(STRINGS "${data}/mit-csail.clf" lines REGEX "^FLASER " LIMIT_COUNT 150)
  set(good "")
  set(some_nan "")
  set(all_nan "")
  set(nan_pose "")
  set(k 0)
  foreach(line IN LISTS lines)
    # ... x y theta odom_x odom_y odom_theta ipc_timestamp hostname logger_timestamp
    string(REGEX REPLACE "^(.*) ([^ ]+) ([^ ]+) ([^ ]+) [^ ]+ [^ ]+ [^ ]+ ([^ ]+ [^ ]+ [^ ]+)$"
                         "\\1 \\2 \\3 \\4 nan nan nan \\5" nan_line "${line}")
    string(REGEX REPLACE "^(.*) [^ ]+ [^ ]+ [^ ]+ ([^ ]+ [^ ]+ [^ ]+ [^ ]+ [^ ]+ [^ ]+)$" "\\1 nan nan nan \\2"
                         nan_pose_line "${line}")
    math(EXPR tenth "${k} % 10")
    string(APPEND good "${line}\n")
    string(APPEND all_nan "${nan_line}\n")
    string(APPEND nan_pose "${nan_pose_line}\n")
    if(tenth EQUAL 9)
      string(APPEND some_nan "${nan_line}\n")
    else()
      string(APPEND some_nan "${line}\n")
    endif()
    math(EXPR k "${k} + 1")
  endforeach()
  file(WRITE "${out}/log_good.clf" "${good}")
  file(WRITE "${out}/log_some_nan_odometry.clf" "${some_nan}")
  file(WRITE "${out}/log_nan_odometry.clf" "${all_nan}")
  file(WRITE "${out}/log_nan_pose.clf" "${nan_pose}")
  file(WRITE "${out}/log_empty.clf" "")
endfunction()

if(MODE STREQUAL "inputs")
  file(MAKE_DIRECTORY "${OUT}")
  _cli_pressure_files("${OUT}")
  _cli_room_pcd("${OUT}/room_m.pcd" "e-3")
  _cli_room_pcd("${OUT}/room_mm.pcd" "")
  file(WRITE "${OUT}/empty.bin" "")
  file(WRITE "${OUT}/empty.pcd" "")
  file(WRITE "${OUT}/no_points.pcd" "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                                    "WIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n")
  _cli_floats("${OUT}/size36.bin" 2.2 1.1 0.3 -1.1 2.2 0.3 2.2 -1.1 0.3)
  # Four x y z points without intensity: as x y z intensity, the first
  # point's intensity is the second point's x, -1.1.
  _cli_floats("${OUT}/xyz48.bin" 2.2 1.1 0.3 -1.1 2.2 0.3 2.2 -1.1 0.3 1.1 2.2 -1.1)
  # Four x y z intensity ring records (20 bytes each): 80 bytes, which 16-byte
  # KITTI records would also fill.
  _cli_floats("${OUT}/xyzir80.bin" 2.2 1.1 0.3 1.1 1.1 -1.1 2.2 0.3 1.1 2.2 2.2 -1.1 0.3 1.1 0.3 1.1 2.2 0.3 1.1 -1.1)
  _cli_carmen_logs("${OUT}" "${DATA}")
  return()
endif()

# ---------------------------------------------------------------- one check

set(command "")
set(after_dashes FALSE)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(k RANGE ${last})
  if(after_dashes)
    list(APPEND command "${CMAKE_ARGV${k}}")
  elseif(CMAKE_ARGV${k} STREQUAL "--")
    set(after_dashes TRUE)
  endif()
endforeach()
if(NOT command OR NOT DEFINED EXPECT_EXIT)
  message(FATAL_ERROR "usage: cmake -DEXPECT_EXIT=N [...] -P cli_check.cmake -- PROGRAM ARGS...")
endif()

execute_process(COMMAND ${command} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REPLACE ";" " " shown "${command}")
set(failures "")
if(NOT code STREQUAL EXPECT_EXIT)
  string(APPEND failures "\n  exit status ${code}, expected ${EXPECT_EXIT}")
endif()
if(DEFINED STDERR_MATCHES AND NOT err MATCHES "${STDERR_MATCHES}")
  string(APPEND failures "\n  stderr does not match '${STDERR_MATCHES}'")
endif()
if(DEFINED STDERR_LINES)
  string(REGEX MATCHALL "\n" breaks "${err}")
  list(LENGTH breaks lines)
  if(lines GREATER STDERR_LINES)
    string(APPEND failures "\n  stderr has ${lines} lines, expected at most ${STDERR_LINES}")
  endif()
endif()
if(DEFINED STDOUT_NOT_MATCHES AND out MATCHES "${STDOUT_NOT_MATCHES}")
  string(APPEND failures "\n  stdout matches '${STDOUT_NOT_MATCHES}'")
endif()
message("$ ${shown}\n-- exit ${code}\n-- stdout:\n${out}-- stderr:\n${err}")
if(failures)
  message(FATAL_ERROR "check failed:${failures}")
endif()
