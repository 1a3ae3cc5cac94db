#pragma once
// What both floor detectors do with bad input: every sample gets a status,
// bad ones are ignored before they reach any filter or sum, and gaps or a
// stuck sensor make the detector restart its short-term state instead of
// trusting stale or frozen data.
#include <cmath>

namespace travkit::floors {

/// What a detector did with one sample.
enum class SampleStatus {
  kAccepted,            ///< used
  kAcceptedAfterGap,    ///< used, but it restarts the short-term state: it came more than max_gap_s after
                        ///< the previous sample, or is the first to move after a stuck sensor
  kRejectedNotFinite,   ///< time or value NaN or infinite: ignored
  kRejectedOutOfRange,  ///< value outside the physically possible range: ignored
  kRejectedTime,        ///< time not after the previous sample's (duplicate or backwards): ignored
  kSensorStuck,         ///< the value has not changed for stuck_after_s: ignored until it moves
};

[[nodiscard]] constexpr bool is_accepted(SampleStatus status) noexcept {
  return status == SampleStatus::kAccepted || status == SampleStatus::kAcceptedAfterGap;
}

/// Sorts incoming (time, value) pairs into the statuses above. It keeps three
/// numbers of state; a rejected sample changes none of them except that a
/// stuck sample still advances the time, so the first moving sample after it
/// is judged against the stuck run, not against the last accepted one.
class SampleGuard {
 public:
  /// All limits come validated from the owner's params; `stuck_after_s` may
  /// be +inf (never stuck).
  SampleGuard(double max_gap_s, double stuck_after_s, double min_value, double max_value) noexcept
      : max_gap_s_(max_gap_s), stuck_after_s_(stuck_after_s), min_value_(min_value), max_value_(max_value) {}

  /// Forgets every sample seen; the next one is accepted as a first sample.
  void reset() noexcept {
    has_previous_ = false;
    was_stuck_ = false;
  }

  /// Classifies the sample and, when it is accepted, sets `dt_s` [s] to the
  /// time since the previous accepted or stuck sample (0 for the first).
  SampleStatus check(double t_s, double value, double& dt_s) noexcept {
    dt_s = 0.0;
    if (!std::isfinite(t_s) || !std::isfinite(value)) return SampleStatus::kRejectedNotFinite;
    if (value < min_value_ || value > max_value_) return SampleStatus::kRejectedOutOfRange;
    if (!has_previous_) {
      has_previous_ = true;
      last_t_s_ = unchanged_since_s_ = t_s;
      last_value_ = value;
      return SampleStatus::kAccepted;
    }
    if (!(t_s > last_t_s_)) return SampleStatus::kRejectedTime;
    dt_s = t_s - last_t_s_;
    last_t_s_ = t_s;
    if (value == last_value_) {
      if (t_s - unchanged_since_s_ >= stuck_after_s_) {
        was_stuck_ = true;
        return SampleStatus::kSensorStuck;
      }
    } else {
      last_value_ = value;
      unchanged_since_s_ = t_s;
    }
    if (was_stuck_ || dt_s > max_gap_s_) {
      was_stuck_ = false;
      return SampleStatus::kAcceptedAfterGap;
    }
    return SampleStatus::kAccepted;
  }

 private:
  double max_gap_s_, stuck_after_s_, min_value_, max_value_;
  double last_t_s_ = 0.0, last_value_ = 0.0, unchanged_since_s_ = 0.0;
  bool has_previous_ = false, was_stuck_ = false;
};

}  // namespace travkit::floors
