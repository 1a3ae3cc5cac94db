#pragma once
// The four noise parameters of the odometry motion model (Thrun, Burgard
// and Fox, Probabilistic Robotics, Sec. 5.4, Table 5.6,
// sample_motion_model_odometry), shared by the differential and the
// omnidirectional model.
#include <cmath>

#include "travkit/core/error.hpp"

namespace travkit::localization {

/// How much the true motion may differ from what odometry reports, as
/// variances that grow with the motion. With rotation r [rad] and
/// translation t [m] of one odometry increment, the sampled rotation has
/// variance alpha1 r^2 + alpha2 t^2 and the translation alpha3 t^2 + alpha4 r^2
/// (Table 5.6 passes these to sample(b^2), a zero-mean draw of variance b^2).
/// The defaults suit a small indoor robot on good floors.
struct OdometryNoise {
  double alpha1 = 0.05;  ///< [rad^2/rad^2] rotation noise from rotation
  double alpha2 = 0.01;  ///< [rad^2/m^2] rotation noise from translation
  double alpha3 = 0.02;  ///< [m^2/m^2] translation noise from translation
  double alpha4 = 0.01;  ///< [m^2/rad^2] translation noise from rotation

  /// \throw travkit::Error naming the first alpha that is not finite and >= 0.
  void validate() const {
    const double values[4] = {alpha1, alpha2, alpha3, alpha4};
    for (int k = 0; k < 4; ++k) {
      if (!(std::isfinite(values[k]) && values[k] >= 0.0)) {
        travkit::detail::throw_error("OdometryNoise.alpha", k + 1, " = ", values[k], " must be finite and >= 0");
      }
    }
  }
};

}  // namespace travkit::localization
