#pragma once
// ElevatorDetector's two inputs, merged in stamp order. The detector wants
// the vertical acceleration and the pressure interleaved in time order, but
// two ROS topics arrive in whatever order their connections deliver them,
// so feeding each message as it comes would make the barometric check
// depend on transport timing. Each stream is queued here and the older
// head of the two is released; a stream waits for the other by at most
// `wait_s` of stamp time (the other sensor may be silent or absent). Free
// of ROS, so the roscore test's reference program merges the same way.
#include <cmath>
#include <deque>
#include <optional>

#include "travkit/floors/elevator_detector.hpp"

namespace travkit_ros {

/// One sample as it reaches the detector, for the caller's sink.
struct FedSample {
  bool is_pressure = false;  ///< false: vertical acceleration [m/s^2]; true: pressure [Pa]
  double t_s = 0.0;          ///< [s] its stamp
  double value = 0.0;        ///< [m/s^2] or [Pa]
  travkit::floors::SampleStatus status = travkit::floors::SampleStatus::kAccepted;
  std::optional<travkit::floors::ElevatorRide> ride;  ///< a ride this acceleration sample ended
};

class ElevatorFeed {
 public:
  /// `wait_s` [s] >= 0: how far in stamp time one stream's queue may run
  /// ahead of an empty other queue before its head is released anyway.
  /// \throw travkit::Error when `params` fail ElevatorParams::validate().
  ElevatorFeed(const travkit::floors::ElevatorParams& params, double wait_s) : detector_(params), wait_s_(wait_s) {}

  /// Queues one sample; `sink(const FedSample&)` gets every sample released.
  template <class Sink>
  void push_acceleration(double t_s, double acc_z_mps2, Sink&& sink) {
    push(acceleration_, t_s, acc_z_mps2, false, sink);
  }
  template <class Sink>
  void push_pressure(double t_s, double pressure_pa, Sink&& sink) {
    push(pressure_, t_s, pressure_pa, true, sink);
  }

  /// Releases everything still queued, in the same merge order.
  template <class Sink>
  void flush(Sink&& sink) {
    release(sink, /*all=*/true);
  }

  [[nodiscard]] const travkit::floors::ElevatorDetector& detector() const noexcept { return detector_; }

 private:
  struct Pending {
    double t_s, value;
  };
  using Queue = std::deque<Pending>;

  template <class Sink>
  void push(Queue& queue, double t_s, double value, bool is_pressure, Sink& sink) {
    // A non-finite stamp cannot be ordered and the detector refuses it
    // anyway; a refused sample changes nothing, so it may go at once.
    if (!std::isfinite(t_s)) return feed(is_pressure, {t_s, value}, sink);
    queue.push_back({t_s, value});
    release(sink, /*all=*/false);
  }

  template <class Sink>
  void release(Sink& sink, bool all) {
    for (;;) {
      const bool a = !acceleration_.empty(), p = !pressure_.empty();
      if (a && p) {
        // Equal stamps: the pressure first, so the acceleration sample sees it.
        take(pressure_.front().t_s <= acceleration_.front().t_s, sink);
      } else if (a && (all || waited(acceleration_))) {
        take(false, sink);
      } else if (p && (all || waited(pressure_))) {
        take(true, sink);
      } else {
        return;
      }
    }
  }

  [[nodiscard]] bool waited(const Queue& queue) const noexcept {
    return queue.back().t_s - queue.front().t_s >= wait_s_;
  }

  template <class Sink>
  void take(bool is_pressure, Sink& sink) {
    Queue& queue = is_pressure ? pressure_ : acceleration_;
    const Pending sample = queue.front();
    queue.pop_front();
    feed(is_pressure, sample, sink);
  }

  template <class Sink>
  void feed(bool is_pressure, const Pending& sample, Sink& sink) {
    FedSample out;
    out.is_pressure = is_pressure;
    out.t_s = sample.t_s;
    out.value = sample.value;
    if (is_pressure) {
      out.status = detector_.update_pressure(sample.t_s, sample.value);
    } else {
      travkit::floors::ElevatorEstimate estimate = detector_.update(sample.t_s, sample.value);
      out.status = estimate.status;
      out.ride = estimate.ride;
    }
    sink(out);
  }

  travkit::floors::ElevatorDetector detector_;
  double wait_s_;
  Queue acceleration_, pressure_;
};

}  // namespace travkit_ros
