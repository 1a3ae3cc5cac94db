#pragma once
// The settings of MultiFloorAmcl beyond AMCL's own: how the particles are
// placed when the robot arrives on another floor.
#include <cmath>
#include <cstddef>

#include "travkit/core/error.hpp"

namespace travkit::localization {

struct MultiFloorAmclParams {
  /// [m] standard deviation of x and of y of the particles drawn around a
  /// link's arrival end, > 0 and finite. It stands for how far apart the
  /// trips merged into the link arrived (FloorMapSet merges ends within 2 m)
  /// and for the odometry's error over the walk since the arrival.
  double link_std_xy_m = 0.5;
  /// [rad] standard deviation of the yaw around the arrival end's heading,
  /// > 0 and finite: a lift is left facing either way, stairs one way.
  double link_std_yaw_rad = 0.5;
  /// [m] how near the estimate, when the robot left the old floor, the
  /// link's end on that floor must be for the link to count as the way
  /// taken, > 0; farther (a staircase never mapped), the arrival is global.
  double max_link_distance_m = 5.0;
  /// [s] how much older than a transition's t_arrival_s (t_end_s without
  /// one) the newest odometry pose at or before it may be for the walk
  /// since the arrival to be added to the arrival end (and how much later
  /// the first kept scan may be, plus 1 s, for the replay), >= 0 and
  /// finite. The estimator reports a change of floor 1.5 s (lift) to 40 s
  /// (stairs) after t_end_s.
  double max_odometry_age_s = 1.0;
  /// [s] span of the odometry kept between floors for that, > 0 and finite.
  double odometry_history_s = 300.0;
  /// Most odometry poses kept between floors, >= 1.
  std::size_t max_odometry_poses = 20000;
  /// Most scans (with their odometry) kept between floors, to be replayed
  /// through the new floor's filter from the link's arrival end on: the
  /// estimator reports stairs up to 40 s after the landing, and a walk that
  /// long on dead reckoning alone can end metres off, beyond what the
  /// arrival's spread covers. 0 = no replay (the arrival end is moved on by
  /// the odometry alone). 400 holds 40 s of a 10 Hz scanner; the scans'
  /// buffers are reused, so nothing is allocated once they are filled.
  std::size_t max_replay_scans = 400;

  /// \throw travkit::Error naming the first field out of range.
  void validate() const {
    using travkit::detail::throw_error;
    const auto positive = [](double v, const char* name) {
      if (!(std::isfinite(v) && v > 0.0)) throw_error("MultiFloorAmclParams.", name, " = ", v, " must be finite and > 0");
    };
    positive(link_std_xy_m, "link_std_xy_m");
    positive(link_std_yaw_rad, "link_std_yaw_rad");
    positive(max_link_distance_m, "max_link_distance_m");
    positive(odometry_history_s, "odometry_history_s");
    if (!(std::isfinite(max_odometry_age_s) && max_odometry_age_s >= 0.0)) {
      throw_error("MultiFloorAmclParams.max_odometry_age_s = ", max_odometry_age_s, " s must be finite and >= 0");
    }
    if (max_odometry_poses < 1) throw_error("MultiFloorAmclParams.max_odometry_poses must be >= 1");
  }
};

}  // namespace travkit::localization
