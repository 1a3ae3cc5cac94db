#pragma once
// Mean and variance of the samples of the last W seconds (the paper's 10 s
// p_hist buffer), O(1) per sample and in fixed memory.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <vector>

namespace travkit::floors {

/// A ring buffer of (time, value) holding the samples no older than
/// `window_s` before the newest, with running sums so mean() and variance()
/// cost O(1). Its capacity is fixed at construction: the owner thins the
/// input to at most `capacity / window_s` samples per second, and if more
/// arrive anyway the oldest go first (the window then spans less time).
///
/// The sums are kept relative to a shift near the data (pressures are
/// ~1e5 Pa, variances ~1 Pa^2: raw sums of squares would cancel away the
/// digits that matter) and are recomputed from the buffer after every
/// `capacity` removals, so rounding cannot accumulate over a long run; that
/// recomputation is amortised O(1).
class WindowedVariance {
 public:
  /// `window_s` [s] > 0, `capacity` >= 2 (checked by the owner's params).
  WindowedVariance(double window_s, std::size_t capacity)
      : window_s_(window_s), times_(std::max<std::size_t>(capacity, 2)), values_(times_.size()) {}

  void clear() noexcept {
    head_ = size_ = removals_ = 0;
    sum_ = sum_sq_ = 0.0;
  }

  /// Appends `value` at `t_s` [s] (non-decreasing, checked by the caller)
  /// and drops samples older than t_s - window_s.
  void push(double t_s, double value) noexcept {
    if (size_ == 0) shift_ = value;
    while (size_ > 0 && (size_ == times_.size() || times_[head_] < t_s - window_s_)) pop_oldest();
    const std::size_t tail = (head_ + size_) % times_.size();
    times_[tail] = t_s;
    values_[tail] = value;
    ++size_;
    const double d = value - shift_;
    sum_ += d;
    sum_sq_ += d * d;
    if (removals_ >= times_.size()) recompute();
  }

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] std::size_t capacity() const noexcept { return times_.size(); }
  [[nodiscard]] double window_s() const noexcept { return window_s_; }

  /// [s] time from the oldest to the newest sample; 0 when empty.
  [[nodiscard]] double span_s() const noexcept {
    return size_ == 0 ? 0.0 : times_[(head_ + size_ - 1) % times_.size()] - times_[head_];
  }

  /// Mean of the window; NaN when empty.
  [[nodiscard]] double mean() const noexcept {
    return size_ == 0 ? std::nan("") : shift_ + sum_ / static_cast<double>(size_);
  }

  /// Population variance of the window (never negative); 0 for fewer than
  /// two samples.
  [[nodiscard]] double variance() const noexcept {
    if (size_ < 2) return 0.0;
    const double n = static_cast<double>(size_);
    const double m = sum_ / n;
    return std::max(0.0, sum_sq_ / n - m * m);
  }

 private:
  void pop_oldest() noexcept {
    assert(size_ > 0);
    const double d = values_[head_] - shift_;
    sum_ -= d;
    sum_sq_ -= d * d;
    head_ = (head_ + 1) % times_.size();
    --size_;
    ++removals_;
  }

  void recompute() noexcept {
    shift_ = mean();
    sum_ = sum_sq_ = 0.0;
    for (std::size_t k = 0; k < size_; ++k) {
      const double d = values_[(head_ + k) % times_.size()] - shift_;
      sum_ += d;
      sum_sq_ += d * d;
    }
    removals_ = 0;
  }

  double window_s_;
  std::vector<double> times_;
  std::vector<double> values_;
  std::size_t head_ = 0, size_ = 0, removals_ = 0;
  double shift_ = 0.0, sum_ = 0.0, sum_sq_ = 0.0;
};

}  // namespace travkit::floors
