#pragma once
// How a first-order low-pass (low_pass_filter.hpp) answers a pressure ramp:
// the delays between a climb's true start and end and the moments its
// filtered pressure leaves the old level's band and settles into the new
// one's. The floor estimator subtracts them to date a transition.
#include <cmath>

namespace travkit::floors {

/// [s] D, how long after a ramp of `speed_pa_per_s` starts from a level the
/// output of a first-order low-pass of time constant `tau_s` [s] leaves a
/// band of half-width `band_pa` [Pa] around that level. The output lags
/// the ramp by v (t - tau (1 - exp(-t / tau))), so D solves
/// D - tau (1 - exp(-D / tau)) = band / v. The left side grows with D
/// (its slope 1 - exp(-D / tau) is positive), so the root is unique and
/// lies in [band / v, band / v + tau]; Newton's method from the upper end
/// of that bracket closes in from above without overshooting (the left
/// side is convex). 0 when the speed is not positive and finite, or the
/// band or tau is not positive.
[[nodiscard]] inline double ramp_exit_delay_s(double tau_s, double band_pa, double speed_pa_per_s) noexcept {
  if (!(speed_pa_per_s > 0.0 && std::isfinite(speed_pa_per_s) && band_pa > 0.0 && tau_s > 0.0)) return 0.0;
  const double r = band_pa / speed_pa_per_s;
  double d = r + tau_s;
  for (int k = 0; k < 30; ++k) {
    const double e = std::exp(-d / tau_s);
    const double f = d - tau_s * (1.0 - e) - r;
    const double slope = 1.0 - e;
    if (!(slope > 0.0) || !(f > 1e-12 * (r + tau_s))) break;
    d -= f / slope;
  }
  return d;
}

/// [s] how long after a ramp of `speed_pa_per_s` stops at a level the
/// low-pass output comes within `band_pa` [Pa] of it. During a long ramp
/// the output trails the input by v tau; after the stop that gap decays as
/// v tau exp(-(t - t1) / tau), so the band is entered tau ln(v tau / band)
/// after the stop, or at once when v tau <= band. 0 for a speed that is
/// not positive and finite, or a band or tau that is not positive.
[[nodiscard]] inline double ramp_settle_delay_s(double tau_s, double band_pa, double speed_pa_per_s) noexcept {
  if (!(speed_pa_per_s > 0.0 && std::isfinite(speed_pa_per_s) && band_pa > 0.0 && tau_s > 0.0)) return 0.0;
  const double gap = speed_pa_per_s * tau_s;
  return gap > band_pa ? tau_s * std::log(gap / band_pa) : 0.0;
}

}  // namespace travkit::floors
