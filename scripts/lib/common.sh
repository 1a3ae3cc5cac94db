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

travkit_missing_packages() {
  local package
  for package in "${TRAVKIT_DEBIAN_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      printf '%s\n' "$package"
    fi
  done
}

# Installs what is missing when run as root; otherwise names it and fails.
travkit_install_packages() {
  local missing
  mapfile -t missing < <(travkit_missing_packages)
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

travkit_jobs() {
  nproc 2>/dev/null || echo 2
}
