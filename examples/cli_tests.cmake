# Tests that the command-line programs refuse the impossible and say when
# nothing in an input was usable (issue 13, item 9). Each cli_* test runs one
# program and checks its exit status exactly (2: a bad command line or a
# malformed file; 1: nothing usable; 0 for the good twin of a bad input) and
# that stderr names the flag or the likely cause on one line. The inputs are
# made at test time in the build tree by common/cli_check.cmake, which also
# runs each check. Included from examples/CMakeLists.txt.
if(NOT TRAVKIT_BUILD_TESTS)
  return()
endif()
if(CMAKE_VERSION VERSION_LESS 3.17)
  message(STATUS "travkit: the cli_* tests need CMake 3.17 (cmake -P script -- args); skipped")
  return()
endif()

set(_cli_check ${CMAKE_CURRENT_LIST_DIR}/common/cli_check.cmake)
set(_cli_in ${CMAKE_CURRENT_BINARY_DIR}/cli_inputs)
set(_cli_data ${PROJECT_SOURCE_DIR}/tests/data)

add_test(NAME cli_inputs
         COMMAND ${CMAKE_COMMAND} -DMODE=inputs -DOUT=${_cli_in} -DDATA=${_cli_data} -P ${_cli_check})
set_tests_properties(cli_inputs PROPERTIES FIXTURES_SETUP cli_inputs LABELS cli)

# travkit_cli_test(<name> EXIT <code> [STDERR <regex>] [STDOUT_NOT <regex>]
#                  [SETUP <fixture>] [NEEDS <fixture>...] COMMAND <target> <args>...)
# STDERR also requires stderr to be one line. No square brackets in the
# regular expressions: they would upset CMake's list splitting.
function(travkit_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 _cli "" "EXIT;STDERR;STDOUT_NOT;SETUP" "NEEDS;COMMAND")
  list(POP_FRONT _cli_COMMAND program)
  set(checks -DEXPECT_EXIT=${_cli_EXIT})
  if(DEFINED _cli_STDERR)
    list(APPEND checks "-DSTDERR_MATCHES=${_cli_STDERR}" -DSTDERR_LINES=1)
  endif()
  if(DEFINED _cli_STDOUT_NOT)
    list(APPEND checks "-DSTDOUT_NOT_MATCHES=${_cli_STDOUT_NOT}")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${checks} -P ${_cli_check} -- $<TARGET_FILE:${program}> ${_cli_COMMAND}
           WORKING_DIRECTORY ${_cli_in})
  set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "cli_inputs;${_cli_NEEDS}" LABELS cli)
  if(DEFINED _cli_SETUP)
    set_tests_properties(${name} PROPERTIES FIXTURES_SETUP ${_cli_SETUP})
  endif()
endfunction()

set(_vlp16 ${_cli_data}/vlp16_indoor_room.pcd)

# ---------------------------------------------------------------- bad numbers: exit 2, the flag named
travkit_cli_test(cli_pff_scan_negative_sensor_height EXIT 2 STDERR "^pff_scan: --sensor-height: '-1' must be > 0"
                 COMMAND pff_scan --input ${_vlp16} --sensor-height -1)
travkit_cli_test(cli_pff_scan_zero_robot_height EXIT 2 STDERR "^pff_scan: --h-r: '0' must be > 0"
                 COMMAND pff_scan --input ${_vlp16} --h-r 0)
travkit_cli_test(cli_pff_scan_zero_resolution EXIT 2 STDERR "^pff_scan: --res-deg: '0' must be > 0"
                 COMMAND pff_scan --input ${_vlp16} --res-deg 0)
travkit_cli_test(cli_pff_scan_negative_fov EXIT 2 STDERR "^pff_scan: --fov-deg: '-90' must be in .0, 360."
                 COMMAND pff_scan --input ${_vlp16} --fov-deg -90)
travkit_cli_test(cli_pff_scan_clearance_above_robot EXIT 2 STDERR "^pff_scan: --min-obstacle-height: 0.5 must be in"
                 COMMAND pff_scan --input ${_vlp16} --min-obstacle-height 0.5)
travkit_cli_test(cli_pff_scan_zero_runs EXIT 2 STDERR "^pff_scan: --runs: '0' must be a whole number"
                 COMMAND pff_scan --input ${_vlp16} --runs 0)
travkit_cli_test(cli_floor_log_negative_noise EXIT 2 STDERR "^floor_log: --noise-pa: '-1' must be in .0, 1000."
                 COMMAND floor_log --simulate flat --noise-pa -1)
travkit_cli_test(cli_amcl_log_zero_particles EXIT 2 STDERR "^amcl_log: --particles-max: '0' must be a whole number"
                 COMMAND amcl_log --log log_good.clf --map map.yaml --out poses.csv --particles-max 0)
travkit_cli_test(cli_amcl_log_bad_odometry EXIT 2 STDERR "^amcl_log: --odometry: 'wheels' must be odom or flaser"
                 COMMAND amcl_log --log log_good.clf --map map.yaml --out poses.csv --odometry wheels)
travkit_cli_test(cli_amcl_log_negative_max_range EXIT 2 STDERR "^amcl_log: --max-range: '-5' must be > 0"
                 COMMAND amcl_log --log log_good.clf --map map.yaml --out poses.csv --max-range -5)
travkit_cli_test(cli_map_from_log_zero_resolution EXIT 2
                 STDERR "^map_from_log: --resolution: '0' must be in .0.01, 1."
                 COMMAND map_from_log --log log_good.clf --out map.yaml --resolution 0)
travkit_cli_test(cli_map_from_log_negative_margin EXIT 2 STDERR "^map_from_log: --margin: '-1' must be in .0, 100."
                 COMMAND map_from_log --log log_good.clf --out map.yaml --resolution 0.1 --margin -1)
travkit_cli_test(cli_simulate_cloud_negative_height EXIT 2 STDERR "^simulate_cloud: --sensor-height: '-0.4' must be"
                 COMMAND simulate_cloud --scene office --sensor-height -0.4 --out office.pcd)
travkit_cli_test(cli_stepper_slice_negative_height EXIT 2 STDERR "^stepper_slice: --z: '-1' must be > 0"
                 COMMAND stepper_slice --out stepper --z -1)
travkit_cli_test(cli_stepper_slice_outside_room EXIT 2
                 STDERR "^stepper_slice: --x, --y: .100, 4. is outside the office"
                 COMMAND stepper_slice --out stepper --x 100)
travkit_cli_test(cli_table4_zero_resolution EXIT 2 STDERR "^table4: --resolution: '0' must be in"
                 COMMAND table4 --out table4 --resolution 0)
travkit_cli_test(cli_building_floors_zero_steps EXIT 2 STDERR "^building_floors: --steps: '0' must be a whole number"
                 COMMAND building_floors --out building --steps 0)

# ---------------------------------------------------------------- malformed KITTI files: exit 2
travkit_cli_test(cli_pff_scan_bin_size EXIT 2
                 STDERR "'size36.bin' has 36 bytes, not a multiple of 16.*multiple of 12: x y z without intensity"
                 COMMAND pff_scan --input size36.bin)
travkit_cli_test(cli_pff_scan_bin_ambiguous EXIT 2
                 STDERR "'xyz48.bin' is ambiguous: its 48 bytes fit 16-byte .* and 12-byte x y z points alike"
                 COMMAND pff_scan --input xyz48.bin)

travkit_cli_test(cli_pff_scan_bin_not_guessed EXIT 2
                 STDERR "'xyzir80.bin' is ambiguous: its 80 bytes fit 16-byte KITTI records .* say --format kitti"
                 COMMAND pff_scan --input xyzir80.bin)
travkit_cli_test(cli_pff_scan_bin_fields EXIT 0 STDOUT_NOT "5 points"
                 COMMAND pff_scan --input xyzir80.bin --format bin --fields x,y,z,i,ring --sensor-height 0.05 --runs 1)
travkit_cli_test(cli_pff_scan_bin_needs_fields EXIT 2 STDERR "^pff_scan: --format bin needs --fields"
                 COMMAND pff_scan --input xyzir80.bin --format bin)
travkit_cli_test(cli_pff_scan_bin_record_size EXIT 2 STDERR "80 bytes is not a multiple of the 24-byte record"
                 COMMAND pff_scan --input xyzir80.bin --format bin --fields x,y,z,i,ring --record-bytes 24)
travkit_cli_test(cli_pff_scan_depth_needs_intrinsics EXIT 2 STDERR "^pff_scan: --depth needs the intrinsics"
                 COMMAND pff_scan --depth ${_cli_data}/kinect2_stairs_frontal_depth.png --fx 366)
travkit_cli_test(cli_pff_scan_bad_wall_policy EXIT 2 STDERR "^pff_scan: --wall-policy: 'wall' must be fixed or crossing"
                 COMMAND pff_scan --input ${_vlp16} --wall-policy wall)
travkit_cli_test(cli_pff_scan_blind_depth_shallow EXIT 2 STDERR "blind_hole_depth_m = 0.01 must be finite and >= hole_depth_m"
                 COMMAND pff_scan --input ${_vlp16} --blind-hole-depth 0.01)
travkit_cli_test(cli_pff_scan_range_limits EXIT 2 STDERR "range_min_m = 5 and range_max_m = 2 must satisfy"
                 COMMAND pff_scan --input ${_vlp16} --range-min 5 --range-max 2)

# ---------------------------------------------------------------- every real frame: the floor from the data, no wall
# Exit 0 and no non-zero wall count in the summary (no square brackets, see above).
set(_any_walls "(1|2|3|4|5|6|7|8|9)(0|1|2|3|4|5|6|7|8|9)* virtual walls")
travkit_cli_test(cli_pff_scan_auto_floor_vlp16 EXIT 0 STDOUT_NOT "${_any_walls}"
                 COMMAND pff_scan --input ${_vlp16} --auto-floor --summary --runs 1)
travkit_cli_test(cli_pff_scan_auto_floor_hesai EXIT 0 STDOUT_NOT "${_any_walls}"
                 COMMAND pff_scan --input ${_cli_data}/hesai_xt16_frame.pcd --auto-floor --summary --runs 1)
travkit_cli_test(cli_pff_scan_auto_floor_kinect EXIT 0 STDOUT_NOT "${_any_walls}"
                 COMMAND pff_scan --input ${_cli_data}/kinect_grabber_frame.pcd --rotate-optical --auto-floor
                         --fov-deg 60 --h-r 1.0 --summary --runs 1)
# The stored stairs cloud is levelled with x down: its up, as gravity.
travkit_cli_test(cli_pff_scan_auto_floor_stairs_cloud EXIT 0 STDOUT_NOT "${_any_walls}"
                 COMMAND pff_scan --input ${_cli_data}/kinect2_stairs_frontal.pcd --gravity -1,0,0 --auto-floor
                         --fov-deg 60 --summary --runs 1)
# The same frame's depth image with its IMU sample (accelerometer -442, 0, 875
# in the camera's x forward, z up; in the optical frame 0, -875, -442).
travkit_cli_test(cli_pff_scan_auto_floor_stairs_depth EXIT 0 STDOUT_NOT "${_any_walls}"
                 COMMAND pff_scan --depth ${_cli_data}/kinect2_stairs_frontal_depth.png --fx 366 --fy 366
                         --cx 255.5 --cy 211.5 --gravity 0,-875,-442 --auto-floor --fov-deg 60 --summary --runs 1)

# ---------------------------------------------------------------- nothing usable: exit 1, the cause named
travkit_cli_test(cli_pff_scan_empty_bin EXIT 1 STDERR "^pff_scan: 'empty.bin' holds no points"
                 COMMAND pff_scan --input empty.bin)
travkit_cli_test(cli_pff_scan_empty_pcd EXIT 1 STDERR "^pff_scan: 'empty.pcd' holds no points .an empty file"
                 COMMAND pff_scan --input empty.pcd)
travkit_cli_test(cli_pff_scan_no_points_pcd EXIT 1 STDERR "^pff_scan: 'no_points.pcd' holds no points .POINTS 0"
                 COMMAND pff_scan --input no_points.pcd)
travkit_cli_test(cli_pff_scan_millimetres EXIT 1 STDERR "all 209 points dropped.*is the file in millimetres"
                 COMMAND pff_scan --input room_mm.pcd --summary --runs 1)
travkit_cli_test(cli_pff_scan_metres EXIT 0 COMMAND pff_scan --input room_m.pcd --summary --runs 1)
travkit_cli_test(cli_pff_scan_optical_frame EXIT 1 STDERR "most are above h_r = 0.4 m: .*needs --rotate-optical"
                 COMMAND pff_scan --input ${_cli_data}/kinect_grabber_frame.pcd --summary --runs 1)
travkit_cli_test(cli_floor_log_hpa EXIT 1
                 STDERR "^floor_log: 'pressure_hpa.csv': all 579 pressures out of range .*is the file in hPa. use --hpa"
                 COMMAND floor_log --pressure pressure_hpa.csv)
travkit_cli_test(cli_floor_log_hpa_with_flag EXIT 0 COMMAND floor_log --pressure pressure_hpa.csv --hpa)
travkit_cli_test(cli_floor_log_pa_with_hpa_flag EXIT 1 STDERR "the file is in Pa already, drop --hpa"
                 COMMAND floor_log --pressure pressure_pa.csv --hpa)
travkit_cli_test(cli_floor_log_milliseconds EXIT 1 STDERR "timestamps look like milliseconds since 1970"
                 COMMAND floor_log --pressure pressure_ms.csv)
travkit_cli_test(cli_floor_log_seconds EXIT 0 COMMAND floor_log --pressure pressure_pa.csv)
travkit_cli_test(cli_floor_log_empty EXIT 1 STDERR "^floor_log: 'pressure_empty.csv' holds no samples"
                 COMMAND floor_log --pressure pressure_empty.csv)
travkit_cli_test(cli_floor_log_acc_milliseconds EXIT 1
                 STDERR "^floor_log: 'acc_ms.csv': .*restarted the elevator detector: timestamps look like milliseconds"
                 COMMAND floor_log --pressure pressure_pa.csv --acc acc_ms.csv)
travkit_cli_test(cli_map_from_log_empty EXIT 1 STDERR "^map_from_log: 'log_empty.clf' holds no FLASER line"
                 COMMAND map_from_log --log log_empty.clf --resolution 0.1 --out empty_map.yaml)
travkit_cli_test(cli_map_from_log_nan_pose EXIT 1
                 STDERR "^map_from_log: 'log_nan_pose.clf': all 150 FLASER lines have a NaN or infinite laser pose"
                 COMMAND map_from_log --log log_nan_pose.clf --resolution 0.1 --out nan_pose_map.yaml)
travkit_cli_test(cli_map_from_log_no_hits EXIT 1
                 STDERR "no beam of the 150 scans hit anything below --max-range 0.001 m.*is --max-range too short"
                 COMMAND map_from_log --log log_good.clf --resolution 0.1 --out no_hits_map.yaml --max-range 0.001)
travkit_cli_test(cli_map_from_log EXIT 0 SETUP cli_map
                 COMMAND map_from_log --log log_good.clf --resolution 0.1 --out map.yaml)
travkit_cli_test(cli_amcl_log_empty EXIT 1 STDERR "^amcl_log: 'log_empty.clf' holds no FLASER line" NEEDS cli_map
                 COMMAND amcl_log --log log_empty.clf --map map.yaml --out poses_empty.csv)
travkit_cli_test(cli_amcl_log_nan_odometry EXIT 1
                 STDERR "^amcl_log: 'log_nan_odometry.clf': all 150 FLASER lines have no finite odometry pose"
                 NEEDS cli_map
                 COMMAND amcl_log --log log_nan_odometry.clf --map map.yaml --out poses_nan.csv --particles-max 500
                         --particles-min 100)
travkit_cli_test(cli_amcl_log_nan_pose EXIT 1
                 STDERR "no FLASER line with finite odometry has a finite laser pose.*use --global"
                 NEEDS cli_map COMMAND amcl_log --log log_nan_pose.clf --map map.yaml --out poses_nan_pose.csv)
travkit_cli_test(cli_amcl_log_no_beams EXIT 1 STDERR "none of the .* updates had a usable beam.*--max-range too short"
                 NEEDS cli_map
                 COMMAND amcl_log --log log_good.clf --map map.yaml --out poses_no_beams.csv --max-range 0.001
                         --particles-max 500 --particles-min 100)
# Asked for raw ODOM lines the log does not have: refused, with the way out.
travkit_cli_test(cli_amcl_log_no_raw_odometry EXIT 1 STDERR "--odometry odom, but the log has no raw ODOM line.*--odometry flaser"
                 NEEDS cli_map COMMAND amcl_log --log log_good.clf --map map.yaml --out poses_odom.csv --odometry odom)
# Some lines NaN: they are skipped and said so; the RMS over the others is a number.
travkit_cli_test(cli_amcl_log_some_nan_odometry EXIT 0
                 STDERR "^amcl_log: skipped 15 of 150 FLASER lines without a finite odometry pose .lines 10, 20,"
                 STDOUT_NOT "nan" NEEDS cli_map
                 COMMAND amcl_log --log log_some_nan_odometry.clf --map map.yaml --out poses_some_nan.csv
                         --particles-max 500 --particles-min 100)

# AMCL on the four bundled real logs (tests/data/laser2d/), maps from their
# corrected poses, localised with their raw odometry (docs/localization.md,
# "On real logs"). Tracking from the first pose, seeds 1-5: the issue's
# limits (RMS <= 0.10 m and 2 deg, no line more than 0.5 m off) on every log.
# Global starts settle within 30 m of travel and kidnappings (carried 5 m
# after 100 m) are found again within 20 m, seeds 1-3 of each log.
function(travkit_real_log_test real_log mode seed)
  add_test(NAME real_log_amcl_${mode}_${real_log}_${seed}
           COMMAND ${CMAKE_COMMAND} -DMAP_FROM_LOG=$<TARGET_FILE:map_from_log> -DAMCL_LOG=$<TARGET_FILE:amcl_log>
                   -DLOG=${PROJECT_SOURCE_DIR}/tests/data/laser2d/${real_log}-corrected.log.gz
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/real_logs/${real_log}-${mode}-${seed} -DSEED=${seed}
                   -DMODE=${mode} ${ARGN} -P ${CMAKE_CURRENT_SOURCE_DIR}/real_log_check.cmake)
endfunction()
foreach(seed RANGE 1 5)
  foreach(real_log csail fhw freiburg-101 seattle)
    travkit_real_log_test(${real_log} track ${seed} -DMAX_RMS_M=0.10 -DMAX_RMS_DEG=2 -DMAX_OFF_PERCENT=0)
  endforeach()
endforeach()
foreach(seed RANGE 1 3)
  foreach(real_log csail fhw freiburg-101 seattle)
    travkit_real_log_test(${real_log} global ${seed} -DMAX_SETTLE_M=30)
    travkit_real_log_test(${real_log} kidnap ${seed} -DMAX_RECOVER_M=20)
  endforeach()
endforeach()

# The floor estimator on 1,000 seeded simulated traces across the ranges of
# docs/floors.md ("On simulated traces"): fails when a target is missed.
add_test(NAME floor_trace_eval COMMAND floor_trace_eval --traces 1000)
