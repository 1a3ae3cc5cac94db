#pragma once
// A 6-DOF pose from a fuzzer's input, shared by the targets that place a
// sensor in 3D.
#include "fuzz_input.hpp"
#include "travkit/core/pose.hpp"

namespace travkit_fuzz {

/// raw: 12 doubles, the top three rows of the matrix as they come (any
/// scale, shear, NaN or inf); otherwise 6 doubles x, y, z [m], roll, pitch,
/// yaw [rad] through make_pose.
inline travkit::Pose3d take_pose3(Input& in, bool raw) {
  travkit::Pose3d pose = travkit::Pose3d::Identity();
  if (raw) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) pose.matrix()(r, c) = in.take<double>();
    return pose;
  }
  double v[6];
  for (double& x : v) x = in.take<double>();
  return travkit::make_pose<double>(v[0], v[1], v[2], v[3], v[4], v[5]);
}

}  // namespace travkit_fuzz
