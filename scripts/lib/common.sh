# Shared by scripts/test and scripts/demo: the Debian packages travkit needs
# and the install step. Sourced, not run.

# Everything the tests, benchmarks, examples and optional adapters need.
TRAVKIT_DEBIAN_PACKAGES=(
  cmake gcc g++ make pkg-config   # gcc: the C compiler PCL's CMake config needs
  libeigen3-dev           # core (required)
  catch2                  # tests (Catch2 v2.13)
  libbenchmark-dev        # benchmarks
  libpcl-dev              # optional adapter travkit::pcl
  liboctomap-dev          # optional adapter travkit::octomap
  libpng-dev              # PNG pictures of the examples
  doxygen                 # API reference (scripts/check-docs)
  clang-14 libclang-rt-14-dev  # second compiler, libFuzzer and the sanitizer runtimes
  pybind11-dev python3-dev     # the Python package travkit (TRAVKIT_BUILD_PYTHON)
  python3-numpy python3-pytest python3-venv  # its arrays, its tests, the install check's clean prefix
)

# ROS 1 as Debian 12 ships it (about 75 packages, 70 s; tf2 18 more): the ROS 1 message
# tests, the nodes of ros/travkit_ros and their test against a real roscore
# (docs/ros.md). Installed apart from the list above, so a system without
# them (another Debian release) still runs everything else.
TRAVKIT_ROS_DEBIAN_PACKAGES=(
  libroscpp-dev libsensor-msgs-dev libstd-msgs-dev libnav-msgs-dev catkin   # the nodes, the message tests
  python3-rospy python3-roslaunch python3-rostopic python3-rosbag python3-sensor-msgs python3-std-msgs  # roscore, the test's publisher, its bag
  libtf2-ros-dev python3-tf2-msgs   # pff_node's ~target_frame (optional in the build), the test's /tf_static
)

travkit_missing_packages() {
  local package
  for package in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      printf '%s\n' "$package"
    fi
  done
}

# Installs what is missing when run as root; otherwise names it and fails.
travkit_install_packages() {
  local missing
  mapfile -t missing < <(travkit_missing_packages "${TRAVKIT_DEBIAN_PACKAGES[@]}")
  if [ "${#missing[@]}" -eq 0 ]; then
    return 0
  fi
  if [ "$(id -u)" -ne 0 ]; then
    echo "travkit: missing Debian packages: ${missing[*]}" >&2
    echo "travkit: install them with: sudo apt-get install ${missing[*]}" >&2
    return 1
  fi
  echo "travkit: installing ${missing[*]} (libpcl-dev takes about 2 minutes)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# The ROS packages, when they can be had; otherwise says why the ROS tests
# will be skipped and carries on (returns 0 either way).
travkit_install_ros_packages() {
  local missing
  mapfile -t missing < <(travkit_missing_packages "${TRAVKIT_ROS_DEBIAN_PACKAGES[@]}")
  if [ "${#missing[@]}" -eq 0 ]; then
    return 0
  fi
  if [ "$(id -u)" -ne 0 ]; then
    echo "travkit: ROS 1 packages missing (${missing[*]}): the ROS tests will be skipped" >&2
    return 0
  fi
  echo "travkit: installing ROS 1: ${missing[*]} (about 70 s)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  if ! apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; then
    echo "travkit: cannot install the ROS 1 packages: the ROS tests will be skipped" >&2
  fi
  return 0
}

travkit_jobs() {
  nproc 2>/dev/null || echo 2
}
