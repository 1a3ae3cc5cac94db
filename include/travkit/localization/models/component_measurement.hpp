#pragma once
// A linear measurement of chosen state components (a position fix, an
// altimeter, an attitude reading), with angle components wrapped.
#include <array>

#include <Eigen/Core>

#include "travkit/core/angles.hpp"

namespace travkit::localization::models {

/// z = (x[Indices]...): H selects components of an N-dimensional state.
/// Components flagged in `is_angle` [rad] have their innovation wrapped to
/// [-pi, pi) and the corrected state component wrapped likewise.
template <int N, int... Indices>
struct ComponentMeasurement {
  static constexpr int kStateDim = N;
  static constexpr int kMeasurementDim = static_cast<int>(sizeof...(Indices));
  static_assert(kMeasurementDim >= 1, "ComponentMeasurement: name at least one state component");
  static_assert(((Indices >= 0 && Indices < N) && ...), "ComponentMeasurement: every index must be in [0, N)");
  using State = Eigen::Matrix<double, N, 1>;
  using Measurement = Eigen::Matrix<double, kMeasurementDim, 1>;
  static constexpr std::array<int, kMeasurementDim> kIndices{Indices...};

  std::array<bool, kMeasurementDim> is_angle{};  ///< per measured component: an angle [rad] to wrap

  [[nodiscard]] Measurement h(const State& x) const {
    Measurement z;
    for (int i = 0; i < kMeasurementDim; ++i) z(i) = x(kIndices[std::size_t(i)]);
    return z;
  }
  [[nodiscard]] Eigen::Matrix<double, kMeasurementDim, N> J_h_x(const State&) const {
    Eigen::Matrix<double, kMeasurementDim, N> H = Eigen::Matrix<double, kMeasurementDim, N>::Zero();
    for (int i = 0; i < kMeasurementDim; ++i) H(i, kIndices[std::size_t(i)]) = 1.0;
    return H;
  }
  [[nodiscard]] Measurement residual(const Measurement& z, const Measurement& z_predicted) const {
    Measurement y = z - z_predicted;
    for (int i = 0; i < kMeasurementDim; ++i) {
      if (is_angle[std::size_t(i)]) y(i) = wrap_to_pi(y(i));
    }
    return y;
  }
  void normalize(State& x) const {
    for (int i = 0; i < kMeasurementDim; ++i) {
      if (is_angle[std::size_t(i)]) x(kIndices[std::size_t(i)]) = wrap_to_pi(x(kIndices[std::size_t(i)]));
    }
  }
};

}  // namespace travkit::localization::models
