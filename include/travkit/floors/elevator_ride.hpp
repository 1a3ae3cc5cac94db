#pragma once
// What the elevator detector reports: the phase of a ride in progress, the
// rides it found, and its counts. Kept apart from the detector so code that
// only consumes rides (logs, pictures, fusion with the floor estimator) does
// not depend on how they are found.
#include <cstddef>
#include <optional>

#include "travkit/floors/sample_guard.hpp"

namespace travkit::floors {

/// Where the detector is in the pulse - cruise - pulse shape of a ride.
enum class RidePhase { kIdle, kAccelerating, kCruising, kDecelerating, kSettling };

/// One ride, reported on the sample that ends it.
struct ElevatorRide {
  double t_start_s = 0.0;  ///< [s] first pulse seen, less the smoothing delay
  double t_end_s = 0.0;    ///< [s] deceleration pulse over, less the smoothing delay
  double height_m = 0.0;   ///< [m] displacement, up positive, bias-corrected (zero speed at both ends)
  /// [m] up positive: the same displacement from the barometer (hypsometric
  /// height between the smoothed pressures at the two ends), set only when
  /// pressure was fed with update_pressure() and was fresh at both ends.
  std::optional<double> barometric_height_m;
};

/// The detector's answer for one sample.
struct ElevatorEstimate {
  SampleStatus status = SampleStatus::kAccepted;  ///< what was done with the sample (see SampleStatus)
  RidePhase phase = RidePhase::kIdle;
  double smoothed_mps2 = 0.0;  ///< [m/s^2] the smoothed acceleration less the resting value
  double activity_mps2 = 0.0;  ///< [m/s^2] RMS of the fast part: high while walking
  std::optional<ElevatorRide> ride;  ///< set on the sample that ends a ride
};

/// Counts since construction or reset().
struct ElevatorStats {
  std::size_t accepted = 0, rejected = 0, gaps = 0, rides = 0;
  std::size_t dropped_moving = 0;     ///< candidates ended by activity (the user walked)
  std::size_t dropped_shape = 0;      ///< pulses too short or too long, or rides too long
  std::size_t dropped_low = 0;        ///< complete candidates below min_ride_height_m
  std::size_t dropped_barometer = 0;  ///< complete candidates the barometer contradicts
};

}  // namespace travkit::floors
