#pragma once
// HybridPose (paper 002, Sec. 3, eq. 3-4): the AMCL-EKF 6-DOF pose, x, y, yaw
// from a planar localiser and z, roll, pitch from an IMU EKF, aligned to a
// cloud's timestamp by interpolation between buffered estimates.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"
#include "travkit/localization/attitude_height_estimate.hpp"
#include "travkit/localization/pose2_estimate.hpp"
#include "travkit/localization/pose3_estimate.hpp"

namespace travkit::localization {

struct HybridPoseParams {
  std::size_t buffer_size = 256;     ///< estimates kept per source, >= 2; the oldest is dropped first
  double max_gap_s = 0.5;            ///< [s] > 0: no interpolation between estimates further apart
  double max_extrapolation_s = 0.0;  ///< [s] >= 0: a stamp this close outside the buffered span takes the end estimate as it is

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    if (buffer_size < 2) travkit::detail::throw_error("HybridPoseParams: buffer_size = ", buffer_size, " must be >= 2");
    if (!(max_gap_s > 0.0) || !std::isfinite(max_gap_s))
      travkit::detail::throw_error("HybridPoseParams: max_gap_s = ", max_gap_s, " must be finite and > 0");
    if (!(max_extrapolation_s >= 0.0) || !std::isfinite(max_extrapolation_s))
      travkit::detail::throw_error("HybridPoseParams: max_extrapolation_s = ", max_extrapolation_s,
                                   " must be finite and >= 0");
  }
};

/// What add() did with an estimate.
enum class BufferResult : std::uint8_t {
  kAppended,           ///< newer than every buffered estimate
  kInserted,           ///< out of order: sorted in among the buffered ones
  kReplaced,           ///< same stamp as a buffered estimate, which it replaced
  kRejectedTooOld,     ///< buffer full and older than its oldest estimate
  kRejectedNonFinite,  ///< NaN/inf in the stamp, pose or covariance
};

/// Why pose_at() found no pose.
enum class LookupStatus : std::uint8_t {
  kOk,
  kEmpty,    ///< a source has no estimate yet
  kTooOld,   ///< before a source's oldest estimate by more than max_extrapolation_s
  kTooNew,   ///< after a source's newest estimate by more than max_extrapolation_s
  kGap,      ///< the estimates around the stamp are more than max_gap_s apart
};

/// Joins a planar estimate (x, y, yaw; AMCL) and an attitude/height estimate
/// (z, roll, pitch; the IMU EKF) into T_map_base = make_pose(x, y, z, roll,
/// pitch, yaw) with a 6x6 covariance over (x, y, z, roll, pitch, yaw). The
/// two sources are independent estimators, so the cross terms between their
/// blocks are zero. Each source is interpolated to the requested stamp on
/// its own: linearly in position, along the shorter arc in angles, and
/// linearly in covariance (between the two neighbours' uncertainties).
/// Stamps outside a source's buffered span are refused (see LookupStatus)
/// unless within max_extrapolation_s, where the end estimate is held.
class HybridPose {
 public:
  /// \throw travkit::Error when params fail validate().
  explicit HybridPose(const HybridPoseParams& params = {}) : params_(params) { params_.validate(); }

  [[nodiscard]] const HybridPoseParams& params() const noexcept { return params_; }
  [[nodiscard]] std::size_t planar_size() const noexcept { return planar_.size(); }
  [[nodiscard]] std::size_t attitude_size() const noexcept { return attitude_.size(); }
  void clear() noexcept {
    planar_.clear();
    attitude_.clear();
  }

  BufferResult add(const Pose2Estimate& e) {
    const bool finite = std::isfinite(e.stamp) && std::isfinite(e.pose.x) && std::isfinite(e.pose.y) &&
                        std::isfinite(e.pose.yaw) && e.covariance.allFinite();
    return finite ? insert(planar_, e) : BufferResult::kRejectedNonFinite;
  }
  BufferResult add(const AttitudeHeightEstimate& e) {
    const bool finite = std::isfinite(e.stamp) && std::isfinite(e.z) && std::isfinite(e.roll) &&
                        std::isfinite(e.pitch) && e.covariance.allFinite();
    return finite ? insert(attitude_, e) : BufferResult::kRejectedNonFinite;
  }

  /// The planar estimate interpolated to `stamp` [s]. Every value handed
  /// out is finite: an interpolated one lies between its two neighbours'
  /// (angles wrapped to [-pi, pi)), however large they are, so estimates at
  /// -1e308 and 1e308 m never overflow to inf.
  [[nodiscard]] std::optional<Pose2Estimate> planar_at(double stamp, LookupStatus* status = nullptr) const {
    return lookup(planar_, stamp, status, [](const Pose2Estimate& a, const Pose2Estimate& b, double t) {
      return Pose2Estimate{blend(a.stamp, b.stamp, t),
                           Pose2{blend(a.pose.x, b.pose.x, t), blend(a.pose.y, b.pose.y, t),
                                 blend_angle(a.pose.yaw, b.pose.yaw, t)},
                           blend(a.covariance, b.covariance, t)};
    });
  }
  /// The attitude/height estimate interpolated to `stamp` [s], finite as planar_at's.
  [[nodiscard]] std::optional<AttitudeHeightEstimate> attitude_at(double stamp, LookupStatus* status = nullptr) const {
    return lookup(attitude_, stamp, status, [](const AttitudeHeightEstimate& a, const AttitudeHeightEstimate& b, double t) {
      AttitudeHeightEstimate e;
      e.stamp = blend(a.stamp, b.stamp, t);
      e.z = blend(a.z, b.z, t);
      e.roll = blend_angle(a.roll, b.roll, t);
      e.pitch = blend_angle(a.pitch, b.pitch, t);
      e.covariance = blend(a.covariance, b.covariance, t);
      return e;
    });
  }

  /// T_map_base at `stamp` [s] (a cloud's timestamp) with its covariance;
  /// nullopt, with the reason in *status, when either source cannot give it.
  [[nodiscard]] std::optional<Pose3Estimate> pose_at(double stamp, LookupStatus* status = nullptr) const {
    const std::optional<Pose2Estimate> planar = planar_at(stamp, status);
    if (!planar) return std::nullopt;
    const std::optional<AttitudeHeightEstimate> attitude = attitude_at(stamp, status);
    if (!attitude) return std::nullopt;
    return combine(*planar, *attitude, stamp);
  }

  /// The 6-DOF estimate from one planar and one attitude/height estimate.
  [[nodiscard]] static Pose3Estimate combine(const Pose2Estimate& planar, const AttitudeHeightEstimate& attitude,
                                             double stamp) {
    Pose3Estimate out;
    out.stamp = stamp;
    out.pose = make_pose<double>(planar.pose.x, planar.pose.y, attitude.z, attitude.roll, attitude.pitch, planar.pose.yaw);
    out.covariance.setZero();
    constexpr int kPlanar[3] = {0, 1, 5};    // x, y, yaw in the 6-DOF order
    constexpr int kAttitude[3] = {2, 3, 4};  // z, roll, pitch
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        out.covariance(kPlanar[i], kPlanar[j]) = planar.covariance(i, j);
        out.covariance(kAttitude[i], kAttitude[j]) = attitude.covariance(i, j);
      }
    }
    return out;
  }

 private:
  // (1 - t) a + t b for t in [0, 1], clamped to [min(a, b), max(a, b)]:
  // a + t (b - a) would overflow for a = -1e308, b = 1e308, and the rounding
  // of either form can step just past DBL_MAX when both are near it.
  static double blend(double a, double b, double t) noexcept {
    const double v = (1.0 - t) * a + t * b;
    return std::clamp(v, std::min(a, b), std::max(a, b));
  }
  static Eigen::Matrix3d blend(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double t) noexcept {
    Eigen::Matrix3d out;
    for (int i = 0; i < 9; ++i) out(i) = blend(a(i), b(i), t);
    return out;
  }
  // Both ends wrapped first: b - a of unwrapped angles can overflow too.
  static double blend_angle(double a, double b, double t) noexcept {
    const double wa = wrap_to_pi(a), wb = wrap_to_pi(b);
    return wrap_to_pi(wa + t * angle_difference(wb, wa));
  }

  template <class T>
  BufferResult insert(std::deque<T>& buffer, const T& e) const {
    if (buffer.empty() || e.stamp > buffer.back().stamp) {
      buffer.push_back(e);
      if (buffer.size() > params_.buffer_size) buffer.pop_front();
      return BufferResult::kAppended;
    }
    auto it = buffer.begin();
    while (it != buffer.end() && it->stamp < e.stamp) ++it;  // first not older
    if (it != buffer.end() && it->stamp == e.stamp) {
      *it = e;
      return BufferResult::kReplaced;
    }
    if (it == buffer.begin() && buffer.size() >= params_.buffer_size) return BufferResult::kRejectedTooOld;
    buffer.insert(it, e);
    if (buffer.size() > params_.buffer_size) buffer.pop_front();
    return BufferResult::kInserted;
  }

  template <class T, class Interpolate>
  std::optional<T> lookup(const std::deque<T>& buffer, double stamp, LookupStatus* status,
                          const Interpolate& interpolate) const {
    const auto fail = [&](LookupStatus why) -> std::optional<T> {
      if (status != nullptr) *status = why;
      return std::nullopt;
    };
    if (buffer.empty()) return fail(LookupStatus::kEmpty);
    if (!(stamp >= buffer.front().stamp - params_.max_extrapolation_s)) return fail(LookupStatus::kTooOld);
    if (!(stamp <= buffer.back().stamp + params_.max_extrapolation_s)) return fail(LookupStatus::kTooNew);
    if (status != nullptr) *status = LookupStatus::kOk;
    if (stamp <= buffer.front().stamp) return held(buffer.front(), stamp);
    if (stamp >= buffer.back().stamp) return held(buffer.back(), stamp);
    // Binary search: the first estimate newer than stamp, and the one before.
    std::size_t lo = 0, hi = buffer.size() - 1;
    while (hi - lo > 1) {
      const std::size_t mid = lo + (hi - lo) / 2;
      (buffer[mid].stamp <= stamp ? lo : hi) = mid;
    }
    const T& a = buffer[lo];
    const T& b = buffer[hi];
    if (b.stamp - a.stamp > params_.max_gap_s) return fail(LookupStatus::kGap);
    T out = interpolate(a, b, (stamp - a.stamp) / (b.stamp - a.stamp));
    out.stamp = stamp;
    return out;
  }

  template <class T>
  static T held(T e, double stamp) {
    e.stamp = stamp;
    return e;
  }

  HybridPoseParams params_;
  std::deque<Pose2Estimate> planar_;
  std::deque<AttitudeHeightEstimate> attitude_;
};

}  // namespace travkit::localization
