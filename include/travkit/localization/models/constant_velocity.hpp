#pragma once
// The linear constant-velocity model in D dimensions driven by white
// acceleration noise: the reference linear case of the EKF.
#include <cmath>

#include <Eigen/Core>

#include "travkit/core/error.hpp"
#include "travkit/localization/ekf.hpp"

namespace travkit::localization::models {

/// State (p_1..p_D [m], v_1..v_D [m/s]); x_{k+1} = x_k + dt v_k on the
/// positions, velocities unchanged. The noise is a continuous white
/// acceleration of spectral density q per axis, which discretises exactly
/// to Q = q [[dt^3/3, dt^2/2], [dt^2/2, dt]] per axis.
template <int D>
struct ConstantVelocityModel {
  static_assert(D >= 1 && D <= 3, "ConstantVelocityModel: D must be 1, 2 or 3");
  static constexpr int kStateDim = 2 * D;
  using Input = NoInput;
  using State = Eigen::Matrix<double, kStateDim, 1>;
  using Matrix = Eigen::Matrix<double, kStateDim, kStateDim>;

  double acceleration_density = 0.1;  ///< q [m^2/s^3]: white acceleration spectral density per axis, >= 0

  /// \throw travkit::Error when acceleration_density is negative or not finite.
  void validate() const {
    if (!(acceleration_density >= 0.0) || !std::isfinite(acceleration_density))
      travkit::detail::throw_error("ConstantVelocityModel: acceleration_density = ", acceleration_density,
                                   " must be finite and >= 0");
  }

  [[nodiscard]] State f(const State& x, const Input&, double dt) const {
    State next = x;
    next.template head<D>() += dt * x.template tail<D>();
    return next;
  }
  [[nodiscard]] Matrix J_f_x(const State&, const Input&, double dt) const {
    Matrix F = Matrix::Identity();
    F.template topRightCorner<D, D>().diagonal().setConstant(dt);
    return F;
  }
  [[nodiscard]] Matrix Q(const State&, const Input&, double dt) const {
    Matrix q = Matrix::Zero();
    const double q_pp = acceleration_density * dt * dt * dt / 3.0;
    const double q_pv = acceleration_density * dt * dt / 2.0;
    const double q_vv = acceleration_density * dt;
    q.template topLeftCorner<D, D>().diagonal().setConstant(q_pp);
    q.template topRightCorner<D, D>().diagonal().setConstant(q_pv);
    q.template bottomLeftCorner<D, D>().diagonal().setConstant(q_pv);
    q.template bottomRightCorner<D, D>().diagonal().setConstant(q_vv);
    return q;
  }
};

}  // namespace travkit::localization::models
