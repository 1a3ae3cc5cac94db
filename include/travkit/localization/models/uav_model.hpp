#pragma once
// The 10-state UAV prediction of paper 003, Sec. 5.3, eq. 9 and 11: Euler
// steps of position, world velocity, roll, pitch, yaw and yaw rate.
#include <cmath>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"
#include "travkit/core/error.hpp"

namespace travkit::localization::models {

/// Index of each component of the UAV state of eq. 9.
enum UavIndex : int { kUavX, kUavY, kUavZ, kUavVx, kUavVy, kUavVz, kUavRoll, kUavPitch, kUavYaw, kUavYawRate };

/// Eq. 11: x_{t+1} = x_t + dt g(x_t, u_t) over the state of eq. 9,
/// (x, y, z [m], vx, vy, vz [m/s] world frame, roll, pitch, yaw [rad],
/// yaw rate [rad/s]), with the input u = (roll, pitch [rad], vertical speed
/// [m/s], yaw rate [rad/s]) commanded to the autopilot, as an AR.Drone takes
/// them. The paper names the terms of g but not their form; travkit's:
///  - horizontal acceleration from the attitude alone, ddot x(x_t): thrust that
///    holds altitude tilted by roll and pitch, g Rz(yaw) (tan pitch,
///    -tan roll / cos pitch), minus a linear drag `drag` * v;
///  - ddot z(x_t, u_t) = vertical_gain (u_vz - vz);
///  - dot roll(x_t, u_t) = attitude_gain (u_roll - roll), the same for pitch;
///  - ddot yaw(x_t, u_t) = yaw_rate_gain (u_yaw_rate - yaw rate).
/// Attitude follows REP-103 (make_pose): positive pitch tips the nose down
/// and accelerates forward, positive roll accelerates to the right (-y).
struct UavModel {
  static constexpr int kStateDim = 10;
  using State = Eigen::Matrix<double, 10, 1>;
  using Input = Eigen::Vector4d;
  using Matrix = Eigen::Matrix<double, 10, 10>;

  double gravity = 9.81;       ///< [m/s^2]
  double drag = 0.5;           ///< [1/s] linear horizontal drag, >= 0
  double attitude_gain = 5.0;  ///< [1/s] first-order roll/pitch response to the command, >= 0
  double vertical_gain = 2.0;  ///< [1/s] first-order vertical speed response, >= 0
  double yaw_rate_gain = 3.0;  ///< [1/s] first-order yaw rate response, >= 0
  double acceleration_density = 0.5;   ///< [m^2/s^3] white acceleration noise per axis, >= 0
  double attitude_rate_density = 0.01; ///< [rad^2/s] white roll/pitch rate noise, >= 0
  double yaw_acceleration_density = 0.05;  ///< [rad^2/s^3] white yaw acceleration noise, >= 0

  /// \throw travkit::Error naming the first negative or non-finite field.
  void validate() const {
    const auto check = [](double v, const char* name) {
      if (!(v >= 0.0) || !std::isfinite(v)) travkit::detail::throw_error("UavModel: ", name, " = ", v, " must be finite and >= 0");
    };
    check(gravity, "gravity");
    check(drag, "drag");
    check(attitude_gain, "attitude_gain");
    check(vertical_gain, "vertical_gain");
    check(yaw_rate_gain, "yaw_rate_gain");
    check(acceleration_density, "acceleration_density");
    check(attitude_rate_density, "attitude_rate_density");
    check(yaw_acceleration_density, "yaw_acceleration_density");
  }

  /// g(x_t, u_t) of eq. 11: the time derivative of the state.
  [[nodiscard]] State rate(const State& x, const Input& u) const {
    const double c = std::cos(x(kUavYaw)), s = std::sin(x(kUavYaw));
    const double bx = gravity * std::tan(x(kUavPitch));
    const double by = -gravity * std::tan(x(kUavRoll)) / std::cos(x(kUavPitch));
    State g;
    g.head<3>() = x.segment<3>(kUavVx);
    g(kUavVx) = c * bx - s * by - drag * x(kUavVx);
    g(kUavVy) = s * bx + c * by - drag * x(kUavVy);
    g(kUavVz) = vertical_gain * (u(2) - x(kUavVz));
    g(kUavRoll) = attitude_gain * (u(0) - x(kUavRoll));
    g(kUavPitch) = attitude_gain * (u(1) - x(kUavPitch));
    g(kUavYaw) = x(kUavYawRate);
    g(kUavYawRate) = yaw_rate_gain * (u(3) - x(kUavYawRate));
    return g;
  }

  [[nodiscard]] State f(const State& x, const Input& u, double dt) const { return x + dt * rate(x, u); }

  [[nodiscard]] Matrix J_f_x(const State& x, const Input&, double dt) const {
    const double c = std::cos(x(kUavYaw)), s = std::sin(x(kUavYaw));
    const double roll = x(kUavRoll), pitch = x(kUavPitch);
    const double cp = std::cos(pitch), cr = std::cos(roll);
    const double bx = gravity * std::tan(pitch), by = -gravity * std::tan(roll) / cp;
    const double dbx_dpitch = gravity / (cp * cp);
    const double dby_droll = -gravity / (cr * cr * cp);
    const double dby_dpitch = -gravity * std::tan(roll) * std::sin(pitch) / (cp * cp);
    Matrix G = Matrix::Zero();  // dg/dx
    G.block<3, 3>(kUavX, kUavVx).setIdentity();
    G(kUavVx, kUavVx) = G(kUavVy, kUavVy) = -drag;
    G(kUavVx, kUavRoll) = -s * dby_droll;
    G(kUavVx, kUavPitch) = c * dbx_dpitch - s * dby_dpitch;
    G(kUavVx, kUavYaw) = -s * bx - c * by;
    G(kUavVy, kUavRoll) = c * dby_droll;
    G(kUavVy, kUavPitch) = s * dbx_dpitch + c * dby_dpitch;
    G(kUavVy, kUavYaw) = c * bx - s * by;
    G(kUavVz, kUavVz) = -vertical_gain;
    G(kUavRoll, kUavRoll) = G(kUavPitch, kUavPitch) = -attitude_gain;
    G(kUavYaw, kUavYawRate) = 1.0;
    G(kUavYawRate, kUavYawRate) = -yaw_rate_gain;
    return Matrix::Identity() + dt * G;
  }

  /// White noise on the accelerations, the roll/pitch rates and the yaw
  /// acceleration, discretised as for a constant-velocity pair
  /// (q [[dt^3/3, dt^2/2], [dt^2/2, dt]]) where a rate integrates into a state.
  [[nodiscard]] Matrix Q(const State&, const Input&, double dt) const {
    Matrix q = Matrix::Zero();
    const double dt2 = dt * dt, dt3 = dt2 * dt;
    for (int axis = 0; axis < 3; ++axis) {
      q(kUavX + axis, kUavX + axis) = acceleration_density * dt3 / 3.0;
      q(kUavX + axis, kUavVx + axis) = q(kUavVx + axis, kUavX + axis) = acceleration_density * dt2 / 2.0;
      q(kUavVx + axis, kUavVx + axis) = acceleration_density * dt;
    }
    q(kUavRoll, kUavRoll) = q(kUavPitch, kUavPitch) = attitude_rate_density * dt;
    q(kUavYaw, kUavYaw) = yaw_acceleration_density * dt3 / 3.0;
    q(kUavYaw, kUavYawRate) = q(kUavYawRate, kUavYaw) = yaw_acceleration_density * dt2 / 2.0;
    q(kUavYawRate, kUavYawRate) = yaw_acceleration_density * dt;
    return q;
  }

  void normalize(State& x) const {
    x(kUavRoll) = wrap_to_pi(x(kUavRoll));
    x(kUavPitch) = wrap_to_pi(x(kUavPitch));
    x(kUavYaw) = wrap_to_pi(x(kUavYaw));
  }
};

}  // namespace travkit::localization::models
