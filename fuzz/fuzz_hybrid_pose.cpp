// localization::HybridPose with planar and attitude/height estimates and
// lookups from the input: stamps, poses, angles and covariances as raw
// doubles (NaN, inf, 1e308, denormals, negative), in or out of order, or
// close together (stamp deltas in ms) so lookups interpolate. Documented:
// the constructor throws travkit::Error for bad params; add() refuses
// non-finite estimates with kRejectedNonFinite; a lookup gives a pose or a
// LookupStatus, never throws. Checked: buffers stay within buffer_size, a
// rejected estimate leaves them unchanged, and every pose handed out is
// finite, stamped with the requested stamp, its yaw and attitude angles
// finite and its covariance finite with zero cross terms between the two
// sources.
//
// Input: u8 flags (bit 0: u16 buffer_size, max_gap_s and
// max_extrapolation_s as raw doubles follow), then records of u8 op:
//  - op & 3 = 0: a planar estimate: stamp, x, y, yaw; 1: an attitude/height
//    estimate: stamp, z, roll, pitch; 2: pose_at(stamp); 3: clear();
//  - the stamp is a raw double, or with bit 2 the last stamp plus an i16
//    count of milliseconds; the other values are raw doubles;
//  - bit 3: the estimate's 3 x 3 covariance follows as 9 raw doubles, else
//    0.01 I.
#include <cmath>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "fuzz_input.hpp"
#include "travkit/localization/hybrid_pose.hpp"

namespace {

using travkit::localization::AttitudeHeightEstimate;
using travkit::localization::BufferResult;
using travkit::localization::HybridPose;
using travkit::localization::LookupStatus;
using travkit::localization::Pose2Estimate;
using travkit_fuzz::check;

Eigen::Matrix3d take_covariance(travkit_fuzz::Input& in, bool raw) {
  if (!raw) return 0.01 * Eigen::Matrix3d::Identity();
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = in.take<double>();
  return m;
}

void check_lookup(const HybridPose& hybrid, double stamp) {
  LookupStatus status = LookupStatus::kOk;
  const auto pose = hybrid.pose_at(stamp, &status);
  check(pose.has_value() == (status == LookupStatus::kOk));
  LookupStatus planar_status = LookupStatus::kOk, attitude_status = LookupStatus::kOk;
  const auto planar = hybrid.planar_at(stamp, &planar_status);
  const auto attitude = hybrid.attitude_at(stamp, &attitude_status);
  check(planar.has_value() == (planar_status == LookupStatus::kOk));
  check(attitude.has_value() == (attitude_status == LookupStatus::kOk));
  check(pose.has_value() == (planar.has_value() && attitude.has_value()));
  if (planar) {
    check(planar->stamp == stamp);
    check(std::isfinite(planar->pose.x) && std::isfinite(planar->pose.y) && std::isfinite(planar->pose.yaw));
    check(planar->covariance.allFinite());
  }
  if (attitude) {
    check(attitude->stamp == stamp);
    check(std::isfinite(attitude->z) && std::isfinite(attitude->roll) && std::isfinite(attitude->pitch));
    check(attitude->covariance.allFinite());
  }
  if (!pose) return;
  check(pose->stamp == stamp);
  check(pose->pose.matrix().allFinite() && pose->covariance.allFinite());
  constexpr int kPlanar[3] = {0, 1, 5}, kAttitude[3] = {2, 3, 4};
  for (const int i : kPlanar)
    for (const int j : kAttitude) check(pose->covariance(i, j) == 0.0 && pose->covariance(j, i) == 0.0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  travkit::localization::HybridPoseParams params;
  params.buffer_size = 16;
  if (in.take_bool()) {
    params.buffer_size = in.take<std::uint16_t>();
    params.max_gap_s = in.take<double>();
    params.max_extrapolation_s = in.take<double>();
  }
  std::optional<HybridPose> hybrid;
  try {
    hybrid.emplace(params);
  } catch (const travkit::Error&) {
    return 0;  // bad params: documented
  }

  double stamp = 0.0;
  for (int record = 0; record < 512 && in.remaining() > 0; ++record) {
    const std::uint8_t op = in.take<std::uint8_t>();
    const int kind = op & 3;
    if (kind == 3) {
      hybrid->clear();
      check(hybrid->planar_size() == 0 && hybrid->attitude_size() == 0);
      continue;
    }
    stamp = (op & 4u) != 0 ? stamp + 1e-3 * in.take<std::int16_t>() : in.take<double>();
    if (kind == 2) {
      check_lookup(*hybrid, stamp);
      continue;
    }
    const double a = in.take<double>(), b = in.take<double>(), c = in.take<double>();
    const Eigen::Matrix3d covariance = take_covariance(in, (op & 8u) != 0);
    const std::size_t planar_before = hybrid->planar_size(), attitude_before = hybrid->attitude_size();
    BufferResult result;
    bool finite = std::isfinite(stamp) && std::isfinite(a) && std::isfinite(b) && std::isfinite(c) &&
                  covariance.allFinite();
    if (kind == 0) {
      result = hybrid->add(Pose2Estimate{stamp, travkit::Pose2{a, b, c}, covariance});
    } else {
      AttitudeHeightEstimate e;
      e.stamp = stamp;
      e.z = a;
      e.roll = b;
      e.pitch = c;
      e.covariance = covariance;
      result = hybrid->add(e);
    }
    check((result == BufferResult::kRejectedNonFinite) == !finite);
    if (result == BufferResult::kRejectedNonFinite || result == BufferResult::kRejectedTooOld) {
      check(hybrid->planar_size() == planar_before && hybrid->attitude_size() == attitude_before);
    }
    check(hybrid->planar_size() <= params.buffer_size && hybrid->attitude_size() <= params.buffer_size);
    check_lookup(*hybrid, stamp);
  }
  return 0;
}
