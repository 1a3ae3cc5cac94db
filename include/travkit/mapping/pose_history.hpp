#pragma once
// The recent planar poses of a robot by time. Some events are reported
// after they happened (a change of floor ends 10-40 s before the barometer
// can tell, and began before that), so placing them needs the pose the
// robot had then, not the pose it has when the event arrives.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <optional>

#include "travkit/core/error.hpp"
#include "travkit/core/pose.hpp"

namespace travkit::mapping {

/// Poses at strictly increasing times, kept for the last `span_s` seconds
/// and never more than `max_poses` of them: memory stays bounded however
/// fast poses come. The oldest are dropped first.
class PoseHistory {
 public:
  /// \throw travkit::Error unless span_s is finite and > 0 and max_poses >= 1.
  PoseHistory(double span_s, std::size_t max_poses) : span_s_(span_s), max_poses_(max_poses) {
    if (!(std::isfinite(span_s) && span_s > 0.0)) {
      travkit::detail::throw_error("PoseHistory: span_s = ", span_s, " s must be finite and > 0");
    }
    if (max_poses == 0) travkit::detail::throw_error("PoseHistory: max_poses must be >= 1");
  }

  /// Appends the pose at t_s [s] and drops what fell out of the span.
  /// \throw travkit::Error when t_s is not finite or not after the newest
  ///        time kept, or the pose is not finite.
  void push(double t_s, const Pose2& pose) {
    if (!std::isfinite(t_s)) travkit::detail::throw_error("PoseHistory: time ", t_s, " s must be finite");
    if (!entries_.empty() && !(t_s > entries_.back().t_s)) {
      travkit::detail::throw_error("PoseHistory: time ", t_s, " s is not after the previous pose's ",
                                   entries_.back().t_s, " s");
    }
    if (!is_finite(pose)) travkit::detail::throw_error("PoseHistory: the pose at ", t_s, " s must be finite");
    entries_.push_back({t_s, pose});
    while (entries_.size() > max_poses_ || entries_.front().t_s < t_s - span_s_) entries_.pop_front();
  }

  /// The pose of the newest entry at or before t_s [s], provided it is at
  /// most max_age_s [s] older than t_s; nullopt when there is none (t_s
  /// before everything kept, or the nearest earlier pose is too old).
  [[nodiscard]] std::optional<Pose2> at(double t_s, double max_age_s) const {
    const auto after = std::upper_bound(entries_.begin(), entries_.end(), t_s,
                                        [](double t, const Entry& e) { return t < e.t_s; });
    if (after == entries_.begin()) return std::nullopt;
    const Entry& e = *std::prev(after);
    if (!(t_s - e.t_s <= max_age_s)) return std::nullopt;
    return e.pose;
  }

  void clear() noexcept { entries_.clear(); }
  [[nodiscard]] std::size_t size() const noexcept { return entries_.size(); }
  [[nodiscard]] bool empty() const noexcept { return entries_.empty(); }
  /// [s] time of the oldest pose kept; precondition: !empty().
  [[nodiscard]] double oldest_s() const noexcept { return entries_.front().t_s; }

 private:
  struct Entry {
    double t_s;
    Pose2 pose;
  };
  double span_s_;
  std::size_t max_poses_;
  std::deque<Entry> entries_;
};

}  // namespace travkit::mapping
