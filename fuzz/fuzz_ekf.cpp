// localization::Ekf predict / update with the bundled models: the unicycle
// with range-bearing and pose fixes, the 2D constant-velocity model with
// position and velocity fixes, the IMU attitude/vertical model with
// roll/pitch and height fixes, and the UAV model of paper 003 with its
// velocity observation and visual pose fix. Model parameters, the initial
// state, dt, inputs, measurements, R (diagonal or a raw full matrix) and
// the gate come from the input, NaN, inf, 1e300, denormals and negative
// values included. Documented: validate() and reset() throw travkit::Error;
// predict / update never throw but refuse a step with a status, leaving
// state and covariance exactly as they were and counting it. Checked after
// every step: state and covariance finite, the covariance exactly
// symmetric with a non-negative diagonal, the refusal counters right.
//
// Input: u8 filter (mod 4: unicycle, constant velocity, attitude/vertical,
// UAV), u8 flags (bit 0: the model's parameters as raw doubles, in
// declaration order, with the range-bearing landmark x, y for the unicycle
// and printed_rotation (bit 2) for the UAV; bit 1: x0 and diag(P0) as raw
// doubles), then records of u8 op:
//  - bit 4 set: a good step (bit 0 clear: predict 0.01 s with a zero input;
//    set: update with z = h(x), R = I);
//  - else bit 0 clear: predict with dt and the input as raw doubles;
//  - else update with measurement bit 1 (0: first model, 1: second), z as
//    raw doubles, R full (bit 2, row by row) or diagonal, and a gate (bit 3:
//    a raw double, taken as the probability of mahalanobis_squared_gate
//    when bit 5 is set; else no gate).
// At most 64 records are run.
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "fuzz_input.hpp"
#include "travkit/localization/chi_square.hpp"
#include "travkit/localization/ekf.hpp"
#include "travkit/localization/models/attitude_vertical_model.hpp"
#include "travkit/localization/models/component_measurement.hpp"
#include "travkit/localization/models/constant_velocity.hpp"
#include "travkit/localization/models/range_bearing_measurement.hpp"
#include "travkit/localization/models/uav_model.hpp"
#include "travkit/localization/models/uav_observation.hpp"
#include "travkit/localization/models/unicycle_model.hpp"

namespace {

using travkit::localization::Ekf;
using travkit::localization::EkfStatus;
using travkit::localization::NoInput;
namespace models = travkit::localization::models;
using travkit_fuzz::check;

template <class Matrix>
Matrix take_matrix(travkit_fuzz::Input& in) {
  Matrix m;
  for (int r = 0; r < m.rows(); ++r)
    for (int c = 0; c < m.cols(); ++c) m(r, c) = in.take<double>();
  return m;
}

template <class Process>
typename Process::Input take_input(travkit_fuzz::Input& in) {
  if constexpr (std::is_same_v<typename Process::Input, NoInput>) {
    return NoInput{};
  } else {
    return take_matrix<typename Process::Input>(in);
  }
}

template <class Process>
typename Process::Input zero_input() {
  if constexpr (std::is_same_v<typename Process::Input, NoInput>) {
    return NoInput{};
  } else {
    return Process::Input::Zero();
  }
}

template <int N>
void check_filter(const Ekf<N>& ekf) {
  check(ekf.state().allFinite() && ekf.covariance().allFinite());
  check(ekf.covariance() == ekf.covariance().transpose());
  check((ekf.covariance().diagonal().array() >= 0.0).all());
}

template <int N, class Measurement>
EkfStatus update(travkit_fuzz::Input& in, Ekf<N>& ekf, const Measurement& model, std::uint8_t op) {
  constexpr int M = Measurement::kMeasurementDim;
  using Vector = Eigen::Matrix<double, M, 1>;
  using Matrix = Eigen::Matrix<double, M, M>;
  if ((op & 16u) != 0) return ekf.update(model, model.h(ekf.state()), Matrix::Identity()).status;
  const Vector z = take_matrix<Vector>(in);
  const Matrix R = (op & 4u) != 0 ? take_matrix<Matrix>(in) : Matrix(take_matrix<Vector>(in).asDiagonal());
  double gate = std::numeric_limits<double>::infinity();
  if ((op & 8u) != 0) {
    gate = in.take<double>();
    if ((op & 32u) != 0) {
      try {
        gate = travkit::localization::mahalanobis_squared_gate(M, gate);
        check(gate > 0.0);
      } catch (const travkit::Error&) {
        return EkfStatus::kOk;  // a probability outside (0, 1): documented
      }
    }
  }
  const auto result = ekf.update(model, z, R, gate);
  if (result.accepted()) check(std::isfinite(result.mahalanobis_squared));
  return result.status;
}

template <int N, class Process, class First, class Second>
void run(travkit_fuzz::Input& in, Ekf<N>& ekf, const Process& process, const First& first, const Second& second) {
  std::size_t refused_predictions = 0, refused_updates = 0;
  check_filter(ekf);
  for (int record = 0; record < 64 && in.remaining() > 0; ++record) {
    const std::uint8_t op = in.take<std::uint8_t>();
    const auto x = ekf.state();
    const auto P = ekf.covariance();
    EkfStatus status;
    const bool is_update = (op & 1u) != 0;
    if (!is_update) {
      const bool good = (op & 16u) != 0;
      const double dt = good ? 0.01 : in.take<double>();
      status = ekf.predict(process, dt, good ? zero_input<Process>() : take_input<Process>(in));
      if (status != EkfStatus::kOk) ++refused_predictions;
    } else {
      status = (op & 2u) != 0 ? update(in, ekf, second, op) : update(in, ekf, first, op);
      if (status != EkfStatus::kOk) ++refused_updates;
    }
    if (status != EkfStatus::kOk) check(ekf.state() == x && ekf.covariance() == P);
    check_filter(ekf);
    check(ekf.rejected_predictions() == refused_predictions && ekf.rejected_updates() == refused_updates);
  }
}

template <int N>
Ekf<N> start(travkit_fuzz::Input& in, bool from_input) {
  Ekf<N> ekf;
  if (!from_input) return ekf;
  using State = typename Ekf<N>::State;
  const State x0 = take_matrix<State>(in);
  const State p0 = take_matrix<State>(in);
  try {
    ekf.reset(x0, p0.asDiagonal());
  } catch (const travkit::Error&) {
    // Non-finite, or P0 not positive definite: documented; keep the default.
  }
  return ekf;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  travkit_fuzz::Input in(data, size);
  const int filter = in.take<std::uint8_t>() % 4;
  const std::uint8_t flags = in.take<std::uint8_t>();
  const bool params = (flags & 1u) != 0, initial = (flags & 2u) != 0;
  try {
    if (filter == 0) {
      models::UnicycleModel process;
      models::RangeBearingMeasurement<3> landmark;
      landmark.landmark = {4.0, 2.0};
      if (params) {
        process.speed_sigma = in.take<double>();
        process.yaw_rate_sigma = in.take<double>();
        landmark.landmark = {in.take<double>(), in.take<double>()};
      }
      process.validate();
      models::ComponentMeasurement<3, 0, 1, 2> pose;
      pose.is_angle = {false, false, true};
      Ekf<3> ekf = start<3>(in, initial);
      run(in, ekf, process, landmark, pose);
    } else if (filter == 1) {
      models::ConstantVelocityModel<2> process;
      if (params) process.acceleration_density = in.take<double>();
      process.validate();
      Ekf<4> ekf = start<4>(in, initial);
      run(in, ekf, process, models::ComponentMeasurement<4, 0, 1>{}, models::ComponentMeasurement<4, 2, 3>{});
    } else if (filter == 2) {
      models::AttitudeVerticalModel process;
      if (params) {
        process.gravity = in.take<double>();
        process.gyro_noise_density = in.take<double>();
        process.accel_noise_density = in.take<double>();
        process.gyro_bias_random_walk = in.take<double>();
      }
      process.validate();
      Ekf<6> ekf = start<6>(in, initial);
      run(in, ekf, process, models::make_roll_pitch_observation(), models::HeightObservation{});
    } else {
      models::UavModel process;
      models::UavVelocityObservation velocity;
      velocity.printed_rotation = (flags & 4u) != 0;
      if (params) {
        double* fields[] = {&process.gravity, &process.drag, &process.attitude_gain, &process.vertical_gain,
                            &process.yaw_rate_gain, &process.acceleration_density, &process.attitude_rate_density,
                            &process.yaw_acceleration_density};
        for (double* f : fields) *f = in.take<double>();
      }
      process.validate();
      Ekf<10> ekf = start<10>(in, initial);
      run(in, ekf, process, velocity, models::make_uav_pose_observation());
    }
  } catch (const travkit::Error&) {
    // A model parameter out of range: documented by validate().
  }
  return 0;
}
