#pragma once
// The low-passed pressures of the transition in progress, newest last, in
// fixed memory: what the floor estimator looks back through to find when
// the pressure settled on the new level.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace travkit::floors {

/// A ring of (time, slow pressure, fast pressure) holding at most one entry
/// per 1 / rate_hz seconds (later samples in between are skipped) and, once
/// full, the newest `capacity` entries (the oldest go first, and
/// dropped() says so). Nothing allocates after the constructor.
class TransitionHistory {
 public:
  /// Which of the two low-passed pressures to search.
  enum class Signal { kSlow, kFast };

  /// `capacity` >= 2 entries, `rate_hz` [Hz] > 0 (the owner's choice).
  TransitionHistory(std::size_t capacity, double rate_hz)
      : min_step_s_(1.0 / rate_hz), entries_(std::max<std::size_t>(capacity, 2)) {}

  void clear() noexcept {
    head_ = size_ = 0;
    dropped_ = false;
  }

  /// Stores the sample at `t_s` [s] (after the newest) unless it is closer
  /// than 1 / rate_hz to the newest one kept.
  void push(double t_s, double slow_pa, double fast_pa) noexcept {
    if (size_ > 0 && t_s - at(size_ - 1).t_s < min_step_s_) return;
    if (size_ == entries_.size()) {
      head_ = (head_ + 1) % entries_.size();
      --size_;
      dropped_ = true;
    }
    entries_[(head_ + size_) % entries_.size()] = {t_s, slow_pa, fast_pa};
    ++size_;
  }

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return entries_.size(); }
  /// Entries were overwritten since clear(): the oldest kept is not the transition's first.
  [[nodiscard]] bool dropped() const noexcept { return dropped_; }

  /// [s] when `signal` settled at `level_pa`: the earliest entry at or
  /// before `t_last_s` that lies within `band_pa` of the level and after
  /// which every entry up to `t_last_s` stays within 2 `band_pa` of it.
  /// Found by walking back from `t_last_s` to the newest entry beyond 2
  /// bands. nullopt when there is no such entry, or when the walk reached
  /// the oldest entry kept after others were dropped (the settling may
  /// have begun earlier than the ring remembers).
  [[nodiscard]] std::optional<double> settled_at(Signal signal, double level_pa, double band_pa,
                                                 double t_last_s) const noexcept {
    std::size_t k = size_;
    while (k > 0 && at(k - 1).t_s > t_last_s) --k;
    std::optional<double> first_in_band;
    for (; k > 0; --k) {
      const double off = std::abs(value(at(k - 1), signal) - level_pa);
      if (off > 2.0 * band_pa) return first_in_band;
      if (off <= band_pa) first_in_band = at(k - 1).t_s;
    }
    return dropped_ ? std::nullopt : first_in_band;
  }

 private:
  struct Entry {
    double t_s = 0.0, slow_pa = 0.0, fast_pa = 0.0;
  };
  [[nodiscard]] const Entry& at(std::size_t k) const noexcept { return entries_[(head_ + k) % entries_.size()]; }
  [[nodiscard]] static double value(const Entry& e, Signal s) noexcept { return s == Signal::kSlow ? e.slow_pa : e.fast_pa; }

  double min_step_s_;
  std::vector<Entry> entries_;
  std::size_t head_ = 0, size_ = 0;
  bool dropped_ = false;
};

}  // namespace travkit::floors
