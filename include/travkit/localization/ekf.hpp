#pragma once
// A generic extended Kalman filter on fixed-size Eigen matrices: user models
// give f, h and their Jacobians; nothing is allocated in predict or update.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "travkit/core/error.hpp"

namespace travkit::localization {

/// Why a step was applied or refused. A refused step leaves state and
/// covariance exactly as they were.
enum class EkfStatus : std::uint8_t {
  kOk,                  ///< applied
  kRejectedNonFinite,   ///< NaN/inf in the input, the model's output or the result
  kRejectedTimeStep,    ///< dt negative or not finite
  /// A matrix that must be a covariance is not: R with a negative variance or
  /// not positive semi-definite, S = H P H^T + R not positive definite, Q
  /// with a negative variance, or a new P with one (see predict / update).
  kRejectedSingular,
  kRejectedGate,        ///< squared Mahalanobis distance above the gate (an outlier)
};

/// The Input of a process model driven by nothing but time.
struct NoInput {};

/// What update() did, with the innovation statistics for consistency tests.
template <int M>
struct EkfUpdateResult {
  EkfStatus status = EkfStatus::kOk;
  /// d^2 = y^T S^-1 y, the SQUARED Mahalanobis distance (the NIS); NaN when
  /// S could not be formed. Compare with a chi-square(M) quantile, not its root.
  double mahalanobis_squared = std::numeric_limits<double>::quiet_NaN();
  Eigen::Matrix<double, M, 1> innovation = Eigen::Matrix<double, M, 1>::Zero();            ///< y = z - h(x), wrapped by the model
  Eigen::Matrix<double, M, M> innovation_covariance = Eigen::Matrix<double, M, M>::Zero();  ///< S = H P H^T + R

  [[nodiscard]] bool accepted() const noexcept { return status == EkfStatus::kOk; }
};

namespace detail {
template <class Model, class Vector, class = void>
struct has_normalize : std::false_type {};
template <class Model, class Vector>
struct has_normalize<Model, Vector, std::void_t<decltype(std::declval<const Model&>().normalize(std::declval<Vector&>()))>>
    : std::true_type {};
/// True when the measurement noise R is a covariance as update() uses it:
/// no negative variance, and its symmetric part (R + R^T) / 2 positive
/// semi-definite (LDLT pivots >= 0 up to a relative 1e-12, so a singular R
/// such as J J^T survives rounding). Precondition: R finite.
template <class Matrix>
[[nodiscard]] bool is_noise_covariance(const Matrix& R) {
  if (!(R.diagonal().array() >= 0.0).all()) return false;
  const Matrix symmetric = 0.5 * R + 0.5 * R.transpose();  // halves first: no overflow
  const Eigen::LDLT<Matrix> ldlt(symmetric);
  if (ldlt.info() != Eigen::Success) return false;
  const auto d = ldlt.vectorD();
  return d.minCoeff() >= -1e-12 * d.cwiseAbs().maxCoeff();
}

template <class Model, class Vector, class = void>
struct has_residual : std::false_type {};
template <class Model, class Vector>
struct has_residual<Model, Vector,
                    std::void_t<decltype(std::declval<const Model&>().residual(std::declval<const Vector&>(),
                                                                               std::declval<const Vector&>()))>>
    : std::true_type {};
}  // namespace detail

/// Extended Kalman filter over an N-dimensional state (N fixed at compile time).
///
/// Process model requirements (`const` members; x a State, u a Model::Input):
///  - `static constexpr int kStateDim` equal to N, a type `Input`;
///  - `State f(x, u, dt)`: the state after dt [s];
///  - `Matrix<N, N> J_f_x(x, u, dt)`: the Jacobian df/dx at (x, u);
///  - `Matrix<N, N> Q(x, u, dt)`: the process noise covariance of that step;
///  - optional `void normalize(State&)`: wraps angle components (applied after f).
/// Measurement model requirements (M = Model::kMeasurementDim):
///  - `static constexpr int kStateDim` equal to N, `static constexpr int kMeasurementDim`;
///  - `Vector<M> h(x)` and `Matrix<M, N> J_h_x(x)`;
///  - optional `Vector<M> residual(z, z_predicted)`: z - z_predicted with angle
///    components wrapped to [-pi, pi) (default: plain difference);
///  - optional `void normalize(State&)`: wraps the state's angle components after
///    the correction.
/// The measurement dimension is a template parameter of update(), taken from
/// the model, so one filter fuses sensors of different dimensions.
template <int N>
class Ekf {
 public:
  static_assert(N > 0, "Ekf: the state dimension N must be positive");
  using State = Eigen::Matrix<double, N, 1>;
  using Covariance = Eigen::Matrix<double, N, N>;

  Ekf() : x_(State::Zero()), P_(Covariance::Identity()) {}
  /// \throw travkit::Error as reset().
  Ekf(const State& x0, const Covariance& P0) { reset(x0, P0); }

  /// Restarts from a state and covariance.
  /// \throw travkit::Error when either has a non-finite entry or P0 is not
  /// symmetric positive definite.
  void reset(const State& x0, const Covariance& P0) {
    if (!x0.allFinite() || !P0.allFinite()) travkit::detail::throw_error("Ekf::reset: x0 or P0 has a non-finite entry");
    if (!P0.isApprox(P0.transpose(), 1e-9) || Eigen::LLT<Covariance>(P0).info() != Eigen::Success)
      travkit::detail::throw_error("Ekf::reset: P0 must be symmetric positive definite");
    x_ = x0;
    P_ = P0;
  }

  [[nodiscard]] const State& state() const noexcept { return x_; }
  [[nodiscard]] const Covariance& covariance() const noexcept { return P_; }
  /// Steps refused since construction (any EkfStatus but kOk).
  [[nodiscard]] std::size_t rejected_predictions() const noexcept { return rejected_predictions_; }
  [[nodiscard]] std::size_t rejected_updates() const noexcept { return rejected_updates_; }

  /// Propagates over dt [s] >= 0 with input u: x = f(x, u, dt),
  /// P = F P F^T + Q, symmetrised. Refused (state untouched) for a bad dt
  /// (kRejectedTimeStep), when f, F, Q or the new P are not finite
  /// (kRejectedNonFinite), or when Q or the new P has a negative variance
  /// (kRejectedSingular: a model's Q is a covariance by contract, and a
  /// negative variance in P would make every later step meaningless).
  template <class Model>
  EkfStatus predict(const Model& model, double dt, const typename Model::Input& u) {
    static_assert(Model::kStateDim == N, "Ekf::predict: the process model's kStateDim differs from the filter's N");
    if (!(dt >= 0.0) || !std::isfinite(dt)) return reject_prediction(EkfStatus::kRejectedTimeStep);
    State x = model.f(x_, u, dt);
    const Covariance F = model.J_f_x(x_, u, dt);
    const Covariance Q = model.Q(x_, u, dt);
    if (!x.allFinite() || !F.allFinite() || !Q.allFinite()) return reject_prediction(EkfStatus::kRejectedNonFinite);
    if (!(Q.diagonal().array() >= 0.0).all()) return reject_prediction(EkfStatus::kRejectedSingular);
    if constexpr (detail::has_normalize<Model, State>::value) model.normalize(x);
    Covariance P = F * P_ * F.transpose() + Q;
    P = 0.5 * (P + P.transpose()).eval();
    if (!P.allFinite()) return reject_prediction(EkfStatus::kRejectedNonFinite);
    if (!(P.diagonal().array() >= 0.0).all()) return reject_prediction(EkfStatus::kRejectedSingular);
    x_ = x;
    P_ = P;
    return EkfStatus::kOk;
  }

  /// Corrects with measurement z of covariance R. `gate_mahalanobis_squared`
  /// bounds the SQUARED Mahalanobis distance d^2 = y^T S^-1 y of the
  /// innovation y (a chi-square(M) quantile, e.g. mahalanobis_squared_gate(M,
  /// 0.99) = 9.21 for M = 2; infinity disables gating). The gain is
  /// K = P H^T S^-1 and the covariance update is Joseph's form
  /// P = (I - K H) P (I - K H)^T + K R K^T, symmetrised, which stays positive
  /// semi-definite under rounding. Refused (state untouched) when z, R, h, H or
  /// the result are not finite (kRejectedNonFinite); when R is not a
  /// covariance (a negative variance, or (R + R^T) / 2 not positive
  /// semi-definite: a "negative noise" would shrink P below zero), S is not
  /// positive definite, or the new P has a negative variance (kRejectedSingular;
  /// the last can happen by rounding when R has an exactly zero variance, so
  /// give an exact sensor a tiny positive one); or when d^2 > gate (kRejectedGate).
  template <class Model>
  EkfUpdateResult<Model::kMeasurementDim> update(const Model& model,
                                                  const Eigen::Matrix<double, Model::kMeasurementDim, 1>& z,
                                                  const Eigen::Matrix<double, Model::kMeasurementDim, Model::kMeasurementDim>& R,
                                                  double gate_mahalanobis_squared = std::numeric_limits<double>::infinity()) {
    static_assert(Model::kStateDim == N, "Ekf::update: the measurement model's kStateDim differs from the filter's N");
    constexpr int M = Model::kMeasurementDim;
    using MeasurementVector = Eigen::Matrix<double, M, 1>;
    EkfUpdateResult<M> result;
    const MeasurementVector z_predicted = model.h(x_);
    const Eigen::Matrix<double, M, N> H = model.J_h_x(x_);
    if (!z.allFinite() || !R.allFinite() || !z_predicted.allFinite() || !H.allFinite())
      return reject_update(result, EkfStatus::kRejectedNonFinite);
    if (!detail::is_noise_covariance(R)) return reject_update(result, EkfStatus::kRejectedSingular);
    if constexpr (detail::has_residual<Model, MeasurementVector>::value) {
      result.innovation = model.residual(z, z_predicted);
    } else {
      result.innovation = z - z_predicted;
    }
    const Eigen::Matrix<double, N, M> PHt = P_ * H.transpose();
    result.innovation_covariance = H * PHt + R;
    result.innovation_covariance = 0.5 * (result.innovation_covariance + result.innovation_covariance.transpose()).eval();
    const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(result.innovation_covariance);
    if (llt.info() != Eigen::Success) return reject_update(result, EkfStatus::kRejectedSingular);
    result.mahalanobis_squared = result.innovation.dot(llt.solve(result.innovation));
    if (!std::isfinite(result.mahalanobis_squared)) return reject_update(result, EkfStatus::kRejectedNonFinite);
    if (result.mahalanobis_squared > gate_mahalanobis_squared) return reject_update(result, EkfStatus::kRejectedGate);

    // K^T = S^-1 H P (S and P symmetric), one solve for all N columns.
    const Eigen::Matrix<double, N, M> K = llt.solve(PHt.transpose()).transpose();
    State x = x_ + K * result.innovation;
    if constexpr (detail::has_normalize<Model, State>::value) model.normalize(x);
    // Joseph's form evaluated as (A P) - ((A P) H^T - K R) K^T with
    // A P = P - K (H P): the same expression reassociated, O(N^2 M) not O(N^3).
    Covariance P;
    P.noalias() = P_ - K * PHt.transpose();
    const Eigen::Matrix<double, N, M> APHt_minus_KR = P * H.transpose() - K * R;
    P.noalias() -= APHt_minus_KR * K.transpose();
    P = 0.5 * (P + P.transpose()).eval();
    if (!x.allFinite() || !P.allFinite()) return reject_update(result, EkfStatus::kRejectedNonFinite);
    if (!(P.diagonal().array() >= 0.0).all()) return reject_update(result, EkfStatus::kRejectedSingular);
    x_ = x;
    P_ = P;
    return result;
  }

 private:
  EkfStatus reject_prediction(EkfStatus why) noexcept {
    ++rejected_predictions_;
    return why;
  }
  template <class Result>
  Result& reject_update(Result& result, EkfStatus why) noexcept {
    ++rejected_updates_;
    result.status = why;
    return result;
  }

  State x_;
  Covariance P_;
  std::size_t rejected_predictions_ = 0;
  std::size_t rejected_updates_ = 0;
};

}  // namespace travkit::localization
