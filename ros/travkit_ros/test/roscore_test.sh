#!/usr/bin/env bash
# The nodes against a real roscore on a loopback port picked for this run:
# parameter errors reported at start-up, then a bag of the bundled VLP-16
# frame and Kinect depth frame played into pff_node and depth_pff_node (and
# into a pff_node with ~target_frame, the static transform on /tf_static),
# every scan and every ~stats message compared with the library's own
# (scan_bag_and_compare.py); then a bag of the stair racer's barometer log
# played into floor_node, its floor events compared with the library's
# (floor_bag_and_compare.py); then synthetic elevator rides (Imu and
# pressure) played into a floor_node with ~use_imu, its elevator_rides
# compared with the library's (elevator_bag_and_compare.py).
#
#   roscore_test.sh NODE_DIR REFERENCE_PROGRAM DATA_DIR [FLOOR_REFERENCE_PROGRAM [ELEVATOR_REFERENCE_PROGRAM]]
#
# Without FLOOR_REFERENCE_PROGRAM the floor_node part is left out, without
# ELEVATOR_REFERENCE_PROGRAM its elevator part.
# TRAVKIT_ROS_TF2=1 says pff_node was built with tf2_ros, 0 without (then
# ~target_frame must stop it at start-up); unset, ldd tells.
#
# Exit status: 0 passed, 1 failed, 77 skipped (no roscore, rospy or rosbag,
# or no tf2_msgs for Python when pff_node has tf: ctest's SKIP_RETURN_CODE). Everything it
# starts runs under `timeout`, in a process group of its own ended by its id
# on exit, so a hung node or master cannot outlive the test or hold up CI.
set -euo pipefail
node_dir=$1
reference=$2
data_dir=$3
floor_reference=${4:-}
elevator_reference=${5:-}
if [ -z "$floor_reference" ]; then elevator_reference=; fi
here=$(cd "$(dirname "$0")" && pwd)
python=/usr/bin/python3

if ! command -v roscore >/dev/null 2>&1 || ! "$python" -c 'import rospy, rosgraph, sensor_msgs.msg' 2>/dev/null; then
  echo "roscore_test: SKIP: roscore or rospy is not installed" \
       "(apt-get install --no-install-recommends python3-roslaunch python3-rospy python3-sensor-msgs)"
  exit 77
fi
if ! command -v rosbag >/dev/null 2>&1 || ! "$python" -c 'import rosbag, std_msgs.msg' 2>/dev/null; then
  echo "roscore_test: SKIP: rosbag or std_msgs for Python is not installed" \
       "(apt-get install --no-install-recommends python3-rosbag python3-std-msgs)"
  exit 77
fi
if [ -z "${TRAVKIT_ROS_TF2:-}" ]; then
  TRAVKIT_ROS_TF2=0
  if ldd "$node_dir/pff_node" 2>/dev/null | grep -q libtf2_ros; then TRAVKIT_ROS_TF2=1; fi
fi
if [ "$TRAVKIT_ROS_TF2" = 1 ] && ! "$python" -c 'import tf2_msgs.msg, geometry_msgs.msg' 2>/dev/null; then
  echo "roscore_test: SKIP: pff_node has tf2_ros but tf2_msgs for Python is not installed" \
       "(apt-get install --no-install-recommends python3-tf2-msgs)"
  exit 77
fi

scratch=$(mktemp -d)
pids=()
cleanup() {
  local pid
  for pid in "${pids[@]}"; do
    kill -INT -- "-$pid" 2>/dev/null || true
  done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL -- "-$pid" 2>/dev/null || true
  done
  rm -rf "$scratch"
}
trap cleanup EXIT

# Starts "$@" in a new process group under a 240 s limit; its pid (= the
# group's id) is appended to pids and left in $started.
start() {
  local log=$1
  shift
  setsid timeout 240 "$@" >"$log" 2>&1 &
  started=$!
  pids+=("$started")
}

port=$("$python" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$scratch/ros_home ROS_LOG_DIR=$scratch/log
unset ROS_HOSTNAME ROS_NAMESPACE
start "$scratch/roscore.log" roscore -p "$port"
for _ in $(seq 200); do
  if "$python" -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' 2>/dev/null; then break; fi
  sleep 0.1
done
if ! "$python" -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)'; then
  echo "roscore_test: FAIL: roscore did not come up on port $port"; cat "$scratch/roscore.log"; exit 1
fi
echo "roscore_test: master at $ROS_MASTER_URI"

# A parameter error stops the node at start-up with exit status 2 and a
# message that names the parameter.
status=0
timeout 30 "$node_dir/pff_node" __name:=bad_params _angle_increment:=-0.1 >"$scratch/bad.log" 2>&1 || status=$?
if [ "$status" -ne 2 ] || ! grep -q "angle_increment" "$scratch/bad.log"; then
  echo "roscore_test: FAIL: a negative ~angle_increment gave exit status $status:"; cat "$scratch/bad.log"; exit 1
fi
echo "roscore_test: a bad parameter is reported at start-up: $(grep -m1 angle_increment "$scratch/bad.log")"
status=0
timeout 30 "$node_dir/depth_pff_node" __name:=bad_period _diagnostics_period:=-1.0 >"$scratch/bad_period.log" 2>&1 ||
  status=$?
if [ "$status" -ne 2 ] || ! grep -q "diagnostics_period" "$scratch/bad_period.log"; then
  echo "roscore_test: FAIL: a negative ~diagnostics_period gave exit status $status:"; cat "$scratch/bad_period.log"
  exit 1
fi
status=0
timeout 30 "$node_dir/pff_node" __name:=bad_tolerance _transform_tolerance:=-0.5 >"$scratch/bad_tolerance.log" 2>&1 ||
  status=$?
if [ "$status" -ne 2 ] || ! grep -q "transform_tolerance" "$scratch/bad_tolerance.log"; then
  echo "roscore_test: FAIL: a negative ~transform_tolerance gave exit status $status:"; cat "$scratch/bad_tolerance.log"
  exit 1
fi
if [ "$TRAVKIT_ROS_TF2" != 1 ]; then
  # Built without tf2_ros: ~target_frame is refused at start-up, by name.
  status=0
  timeout 30 "$node_dir/pff_node" __name:=no_tf _target_frame:=base_link >"$scratch/no_tf.log" 2>&1 || status=$?
  if [ "$status" -ne 2 ] || ! grep -q "target_frame = 'base_link' needs tf" "$scratch/no_tf.log"; then
    echo "roscore_test: FAIL: ~target_frame without tf2_ros gave exit status $status:"; cat "$scratch/no_tf.log"; exit 1
  fi
  echo "roscore_test: built without tf2_ros, ~target_frame is refused: $(grep -m1 target_frame "$scratch/no_tf.log")"
fi
if [ -n "$floor_reference" ]; then
  status=0
  timeout 30 "$node_dir/floor_node" __name:=bad_floor_params _window_s:=500.0 >"$scratch/bad_floor.log" 2>&1 || status=$?
  if [ "$status" -ne 2 ] || ! grep -q "window_s" "$scratch/bad_floor.log"; then
    echo "roscore_test: FAIL: floor_node with ~window_s = 500 gave exit status $status:"; cat "$scratch/bad_floor.log"; exit 1
  fi
  echo "roscore_test: a bad floor_node parameter is reported at start-up: $(grep -m1 window_s "$scratch/bad_floor.log")"
fi
if [ -n "$elevator_reference" ]; then
  status=0
  timeout 30 "$node_dir/floor_node" __name:=bad_elevator_params _use_imu:=true _elevator_min_pulse_s:=-1.0 \
    >"$scratch/bad_elevator.log" 2>&1 || status=$?
  if [ "$status" -ne 2 ] || ! grep -q "min_pulse_s" "$scratch/bad_elevator.log"; then
    echo "roscore_test: FAIL: floor_node with ~elevator_min_pulse_s = -1 gave exit status $status:"
    cat "$scratch/bad_elevator.log"; exit 1
  fi
  echo "roscore_test: a bad elevator parameter is reported at start-up: $(grep -m1 min_pulse_s "$scratch/bad_elevator.log")"
fi

start "$scratch/cloud_node.log" "$node_dir/pff_node" cloud_in:=/points scan:=/scan \
  _angle_min:=-3.141592653589793 _angle_max:=3.141592653589793 _angle_increment:=0.006981317007977318 \
  _min_height:=0.05 _max_height:=0.40 _range_min:=0.05 _range_max:=30.0 _sensor_height:=0.40 \
  _output_frame_id:=base_scan _diagnostics_period:=0.0 _min_heigth:=0.5
cloud_node=$started
start "$scratch/depth_node.log" "$node_dir/depth_pff_node" image:=/camera/depth/image_raw scan:=/depth_scan \
  _sensor_height:=0.6 _range_min:=0.45 _range_max:=10.0
depth_node=$started
nodes=("$cloud_node" "$depth_node")
tf_args=()
if [ "$TRAVKIT_ROS_TF2" = 1 ]; then
  # The sensor's pose from tf (base_link -> velodyne, published by the
  # test), not from ~sensor_*; the scan in base_link.
  start "$scratch/tf_node.log" "$node_dir/pff_node" __name:=tf_pff_node cloud_in:=/tf_points scan:=/tf_scan \
    _angle_min:=-3.141592653589793 _angle_max:=3.141592653589793 _angle_increment:=0.006981317007977318 \
    _min_height:=0.05 _max_height:=0.40 _range_min:=0.05 _range_max:=30.0 \
    _target_frame:=base_link _transform_tolerance:=0.05
  nodes+=("$started")
  tf_args=(--tf)
fi
if [ -n "$floor_reference" ]; then
  # Without ~use_imu; the elevator parameter it is given must be named as ignored.
  start "$scratch/floor_node.log" "$node_dir/floor_node" pressure:=/pressure _elevator_settle_s:=2.0
  floor_node=$started
  nodes+=("$floor_node")
fi
if [ -n "$elevator_reference" ]; then
  # With ~use_imu, in /elevator; the synthetic Imu's +x is up when it gives no orientation.
  start "$scratch/elevator_node.log" "$node_dir/floor_node" __ns:=/elevator _use_imu:=true \
    _imu_up_x:=1.0 _imu_up_y:=0.0 _imu_up_z:=0.0
  nodes+=("$started")
fi

status=0
timeout 200 "$python" "$here/scan_bag_and_compare.py" --reference "$reference" --data "$data_dir" \
  --bag "$scratch/scans.bag" "${tf_args[@]}" || status=$?
if [ -n "$floor_reference" ]; then
  # The stair racer: 33 climbs by stairs and 33 rides down over ten hours,
  # played at 2000 times real time (about 19 s).
  timeout 100 "$python" "$here/floor_bag_and_compare.py" --reference "$floor_reference" \
    --log "$data_dir/baro/pa/everest_stairs.csv" --bag "$scratch/pressure.bag" --rate 2000 || status=$?
fi
if [ -n "$elevator_reference" ]; then
  # Four synthetic rides over about 130 s, played at 5 times real time (about 26 s).
  timeout 100 "$python" "$here/elevator_bag_and_compare.py" --reference "$elevator_reference" \
    --bag "$scratch/elevator.bag" --csv "$scratch/elevator.csv" --ns /elevator --plain-node /floor_node \
    --rate 5 || status=$?
fi

for node in "${nodes[@]}"; do
  if ! kill -0 "$node" 2>/dev/null; then
    echo "roscore_test: FAIL: a node exited early"; status=1
  fi
  kill -INT -- "-$node" 2>/dev/null || true
done
wait "${nodes[@]}" 2>/dev/null || true
grep -h "processing\|dropped a cloud" "$scratch/cloud_node.log" "$scratch/depth_node.log" || true
if [ "$TRAVKIT_ROS_TF2" = 1 ]; then
  grep -h "processing\|dropped a cloud\|target_frame" "$scratch/tf_node.log" || true
  # The cloud from a frame tf does not know: an error naming both frames.
  if ! grep -q "dropped a cloud: no transform from 'lidar_without_tf' to target_frame 'base_link'" "$scratch/tf_node.log"; then
    echo "roscore_test: FAIL: the tf node did not report the cloud it had no transform for"; status=1
  fi
  # The sensor is 0.12 m, -0.05 m off base_link's origin: the scan's origin
  # is under the sensor, in a frame the node broadcasts, and it says so.
  if ! grep -q "is 0.120 m, -0.050 m from target_frame 'base_link''s origin: the scans are in frame 'velodyne_footprint'" \
      "$scratch/tf_node.log"; then
    echo "roscore_test: FAIL: the tf node did not report the scan frame for the sensor's offset from base_link"; status=1
  fi
fi
if [ -n "$floor_reference" ]; then
  grep -h "dropped a pressure sample\|samples used" "$scratch/floor_node.log" || true
  # The NaN pressure and the stamp 1000 s back in the bag: each logged as
  # dropped, and the node ran on (checked above, and the events after them
  # matched the library's).
  if ! grep -q "dropped a pressure sample: .* is not finite" "$scratch/floor_node.log"; then
    echo "roscore_test: FAIL: floor_node did not report the NaN pressure"; status=1
  fi
  if ! grep -q "dropped a pressure sample: stamp .* is not after the previous one" "$scratch/floor_node.log"; then
    echo "roscore_test: FAIL: floor_node did not report the stamp going backwards"; status=1
  fi
  if ! grep -q "elevator_settle_s is set but ~use_imu is false" "$scratch/floor_node.log"; then
    echo "roscore_test: FAIL: floor_node without ~use_imu did not name ~elevator_settle_s as ignored"; status=1
  fi
fi
if [ -n "$elevator_reference" ]; then
  grep -h "dropped an Imu sample\|elevator detector" "$scratch/elevator_node.log" || true
  # The NaN acceleration and the Imu stamp 1000 s back: each logged as
  # dropped, counted once at shutdown, and the node ran on (the rides after
  # them matched the library's).
  if ! grep -q "dropped an Imu sample: .* is not finite" "$scratch/elevator_node.log"; then
    echo "roscore_test: FAIL: floor_node did not report the NaN acceleration"; status=1
  fi
  if ! grep -q "dropped an Imu sample: stamp .* is not after the previous one" "$scratch/elevator_node.log"; then
    echo "roscore_test: FAIL: floor_node did not report the Imu stamp going backwards"; status=1
  fi
  if ! grep -q "elevator detector: 13000 Imu samples used, 1 not finite, 0 out of range, 1 out of order, 0 stuck; 4 rides" \
      "$scratch/elevator_node.log"; then
    echo "roscore_test: FAIL: floor_node's elevator totals at shutdown are not 13000 used, 1 + 1 dropped, 4 rides"
    status=1
  fi
fi
# The misspelt ~min_heigth is named at start-up (and changes nothing).
if ! grep -q "min_heigth is not one of this node's" "$scratch/cloud_node.log"; then
  echo "roscore_test: FAIL: the unknown parameter ~min_heigth was not reported"; status=1
fi
if ! grep -q "dropped a cloud" "$scratch/cloud_node.log"; then
  echo "roscore_test: FAIL: the malformed cloud was not reported"; status=1
fi
if [ "$status" -ne 0 ]; then
  echo "--- cloud node"; cat "$scratch/cloud_node.log"; echo "--- depth node"; cat "$scratch/depth_node.log"
  if [ "$TRAVKIT_ROS_TF2" = 1 ]; then echo "--- tf node"; cat "$scratch/tf_node.log"; fi
  if [ -n "$floor_reference" ]; then echo "--- floor node"; tail -n 100 "$scratch/floor_node.log"; fi
  if [ -n "$elevator_reference" ]; then echo "--- elevator floor node"; tail -n 100 "$scratch/elevator_node.log"; fi
  echo "roscore_test: FAILED"
  exit 1
fi
echo "roscore_test: passed"
