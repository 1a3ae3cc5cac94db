// SPDX-License-Identifier: BSD-3-Clause
// travkit.floors: the barometric floor estimator and the elevator detector,
// fed sample by sample or from whole numpy arrays, with their events as
// Python objects; the hypsometric formula.
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "travkit/floors/barometric_floor_estimator.hpp"
#include "travkit/floors/elevator_detector.hpp"
#include "travkit/floors/pressure_altitude.hpp"

namespace travkit_python {

namespace {

namespace fl = travkit::floors;

/// Two float64 arrays of one length, as contiguous arrays (a copy only
/// when the input is not float64 or not contiguous).
std::pair<py::array_t<double>, py::array_t<double>> samples(const py::handle& t, const py::handle& v, const char* who,
                                                            const char* value_name) {
  using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;
  Array times = Array::ensure(t), values = Array::ensure(v);
  if (!times || !values || times.ndim() != 1 || values.ndim() != 1 || times.size() != values.size()) {
    PyErr_Clear();
    throw py::type_error(std::string(who) + ": t_s and " + value_name + " must be one-dimensional numeric arrays of "
                         "one length");
  }
  return {times, values};
}

void bind_enums(py::module_& m) {
  py::enum_<fl::SampleStatus>(m, "SampleStatus", "What was done with one sample.")
      .value("ACCEPTED", fl::SampleStatus::kAccepted)
      .value("ACCEPTED_AFTER_GAP", fl::SampleStatus::kAcceptedAfterGap)
      .value("REJECTED_NOT_FINITE", fl::SampleStatus::kRejectedNotFinite)
      .value("REJECTED_OUT_OF_RANGE", fl::SampleStatus::kRejectedOutOfRange)
      .value("REJECTED_TIME", fl::SampleStatus::kRejectedTime)
      .value("SENSOR_STUCK", fl::SampleStatus::kSensorStuck);
  py::enum_<fl::FloorState>(m, "FloorState", "The state of Algorithm 1.")
      .value("UNKNOWN", fl::FloorState::kUnknown)
      .value("ON_FLOOR", fl::FloorState::kOnFloor)
      .value("ON_STAIRS", fl::FloorState::kOnStairs);
  py::enum_<fl::TransitionKind>(m, "TransitionKind", "How a change of floor was made.")
      .value("STAIRS", fl::TransitionKind::kStairs)
      .value("ELEVATOR", fl::TransitionKind::kElevator);
  py::enum_<fl::RidePhase>(m, "RidePhase", "Where the elevator detector is in a ride.")
      .value("IDLE", fl::RidePhase::kIdle)
      .value("ACCELERATING", fl::RidePhase::kAccelerating)
      .value("CRUISING", fl::RidePhase::kCruising)
      .value("DECELERATING", fl::RidePhase::kDecelerating)
      .value("SETTLING", fl::RidePhase::kSettling);
}

void bind_estimator(py::module_& m) {
  using P = fl::FloorEstimatorParams;
  ParamsClass<P>(m, "FloorEstimatorParams", "Parameters of the barometric floor estimator (paper 001, Algorithm 1).")
      .field("low_pass_cutoff_hz", &P::low_pass_cutoff_hz, "LPF cut-off [Hz] (paper: 0.1 Hz), in (0, 10]")
      .field("window_s", &P::window_s, "p_hist length [s] by time, not count (paper: 10 s), in [1, 120]")
      .field("stairs_variance_pa2", &P::stairs_variance_pa2, "thresh1 [Pa^2]: window variance above which the user is on stairs, over and above noise_margin times the noise variance left after the LPF. A 10 s window over a climb at v m/s holds a ramp of 118 v Pa, of variance (118 v)^2 / 12: 26 Pa^2 at 0.15 m/s, 145 Pa^2 at 0.35 m/s.")
      .field("min_floor_dwell_s", &P::min_floor_dwell_s, "[s] after arriving on a floor the variance rule cannot start a transition again for this long: the window still holds the end of the climb. In [0, window_s].")
      .field("noise_margin", &P::noise_margin, "Both thresholds are raised by this many times the variance the sensor noise keeps after the LPF (measured, see noise_time_constant_s): 10 Pa RMS at 10 Hz keeps ~3 Pa^2, at 1 Hz ~30 Pa^2, so one default serves both. The windowed variance of pure noise stays below ~4 times that over hours. In [0, 100].")
      .field("noise_time_constant_s", &P::noise_time_constant_s, "[s] time constant of the noise estimate (half the mean squared difference of consecutive raw samples, off the stairs), in [1, 3600].")
      .field("new_floor_mahalanobis", &P::new_floor_mahalanobis, "thresh2: Mahalanobis distance beyond which the floor reached is new. With min_floor_sigma_pa it sets the match radius, 3 * 6 = 18 Pa (1.5 m): half the smallest storey height.")
      .field("fast_cutoff_hz", &P::fast_cutoff_hz, "[Hz] cut-off of a second, fast low-pass on which levels, plateaus and speeds are judged: 1 Hz lets a 3 s stop between two rides show, which the 0.1 Hz filter smears over 5 s. In [low_pass_cutoff_hz, 50].")
      .field("level_band_pa", &P::level_band_pa, "[Pa] half-width of a plateau, at least: while the fast pressure stays this close to its running mean the user is standing still. Raised to level_band_sigmas times the fast pressure's measured noise. 3 Pa is 0.25 m. In (0, 100].")
      .field("level_band_sigmas", &P::level_band_sigmas, "see level_band_pa, in [0, 20]")
      .field("departure_pa", &P::departure_pa, "[Pa] leaving the floor's level by this much starts a transition even while the window variance stays below thresh1 (a slow walker, a sparse logger); raised to twice the plateau band. 12 Pa is 1 m, a third of a storey. In (0, 1000].")
      .field("min_transition_speed_mps", &P::min_transition_speed_mps, "[m/s] the slowest a change of floor goes, as height over the time from the last sample on one level to the first on the next. A slower change is weather or the building's own pressure and moves the drift offset instead; the floor stays. People climb at 0.15-0.35 m/s and slow walkers at 0.05 m/s and more. Indoor pressure can swing much faster than weather (about 100 Pa/h at most): a phone lying on a shelf saw 59 Pa in 150 s, 0.04 m/s by this measure. The line sits between the two, and the margin is thin: see docs/floors.md, 'Limits'. In [0, 1].")
      .field("min_turn_height_m", &P::min_turn_height_m, "[m] a change of direction between floors counts as a stop at the turning point once it is this far from where the transition began: a sparse logger may catch the bottom of a ride once before the climb back up; smaller turns are gusts and half-landings. In [0, 100].")
      .field("ride_speed_mps", &P::ride_speed_mps, "[m/s] a transition is an elevator ride when it is at least ride_min_height_m high and at least ride_share of its height was covered at this speed or more (over speed_span_s). People rarely pass 0.5 m/s of height on stairs even racing; the slowest elevators of a building run at 1 m/s, and a one-floor ride peaks at about 1 m/s. The share keeps a pressure step (a stairwell door, pressurised against smoke) from making a climb a ride, and a slow walk to the lift before the ride from making the ride stairs. In (0, 20].")
      .field("ride_share", &P::ride_share, "see ride_speed_mps, in (0, 1]")
      .field("ride_min_height_m", &P::ride_min_height_m, "[m] see ride_speed_mps, in [0, 100]")
      .field("speed_span_s", &P::speed_span_s, "[s] the vertical speed is measured between the means of consecutive blocks of samples this long (one sample each for a slower logger): long against noise and door pulses, short against a one-floor ride (about 5 s from door to door). In (0, 60].")
      .field("ride_stop_s", &P::ride_stop_s, "[s] a plateau this long ends a ride: two rides with a stop of 3 s or more between them are two events. In (0, 60].")
      .field("stairs_stop_min_s", &P::stairs_stop_min_s, "[s] shortest and longest plateau that ends a stair transition. In between it is 4 plateau bands over the transition's average speed, the time a slow continuation would take to leave the plateau. A landing shows as a plateau of its own length plus the low-pass's smear of the flights on either side (3 s of landing at 0.25 m/s look like 6-8 s with a noisy sensor), so 10 s, the paper's window, bridges the landings of a normal climb. In (0, stairs_stop_max_s], and up to 600 s.")
      .field("stairs_stop_max_s", &P::stairs_stop_max_s, "see stairs_stop_min_s")
      .field("min_floor_sigma_pa", &P::min_floor_sigma_pa, "[Pa] lower bound on a floor's sigma: a floor's own spread is only the filtered noise (~1 Pa), far tighter than how well a 10 s mean after a climb and a drift correction repeat. 6 Pa is half a metre.")
      .field("floor_learning_s", &P::floor_learning_s, "[s] a new floor's mean is the average of its first this many steady seconds; after that it is fixed and the drift absorbs every slow change.")
      .field("max_floors", &P::max_floors, "floors kept; once full the nearest floor is reported, in [1, 4096]")
      .field("drift_time_constant_s", &P::drift_time_constant_s, "[s] time constant of the drift offset, learned while steady on a known floor: long against noise, short against weather (1 hPa/h moves 1.7 Pa in 60 s); the tracker follows the rate as well, so weather's ramps leave no lag. In [1, 3600].")
      .field("max_drift_rate_pa_per_s", &P::max_drift_rate_pa_per_s, "[Pa/s] the fastest drift assumed (2 hPa/h, a passing front): a floor match after t seconds without a drift fix widens sigma by rate * t.")
      .field("temperature_k", &P::temperature_k, "air column for the hypsometric heights [K], in [200, 350]")
      .field("max_history_rate_hz", &P::max_history_rate_hz, "p_hist stores at most this many samples per second [Hz], in [1, 1000]")
      .field("max_gap_s", &P::max_gap_s, "[s] a silence (missing or rejected samples) up to this long is bridged: a transition in progress goes on. A longer one ends it (reported as tentative, ended_by_gap) and restarts filters and window, as the user may have moved unseen. Loggers that sample every 20-60 s need 120 s. In (0, inf).")
      .field("stuck_after_s", &P::stuck_after_s, "[s] an unchanged raw value this long means a stuck sensor; may be +inf")
      .field("min_pressure_pa", &P::min_pressure_pa, "[Pa] lower bound of a plausible reading (9 km altitude)")
      .field("max_pressure_pa", &P::max_pressure_pa, "[Pa] upper bound of a plausible reading")
      .finish();

  using T = fl::FloorTransition;
  py::class_<T>(m, "FloorTransition", "A change of floor, reported on the sample that ends it (or by finish()).")
      .def_readonly("t_start_s", &T::t_start_s, "[s] the last sample on the old floor's level")
      .def_readonly("t_end_s", &T::t_end_s, "[s] the first sample on the new floor's level")
      .def_readonly("from_floor", &T::from_floor)
      .def_readonly("to_floor", &T::to_floor)
      .def_readonly("new_floor", &T::new_floor, "to_floor was created by this transition")
      .def_readonly("after_gap", &T::after_gap, "the data had a gap or a stuck sensor in between")
      .def_readonly("height_change_m", &T::height_change_m, "[m] up positive")
      .def_readonly("kind", &T::kind, "TransitionKind")
      .def_readonly("peak_speed_mps", &T::peak_speed_mps, "[m/s]")
      .def_readonly("average_speed_mps", &T::average_speed_mps, "[m/s]")
      .def_readonly("tentative", &T::tentative, "the data ended or broke off before the new level held")
      .def_readonly("ended_by_gap", &T::ended_by_gap)
      .def_readonly("longest_gap_s", &T::longest_gap_s, "[s]")
      .def_readonly("t_departure_s", &T::t_departure_s,
                    "[s] when the height began to change (the low-pass's lag undone), or None")
      .def_readonly("t_arrival_s", &T::t_arrival_s, "[s] when the height stopped changing, or None")
      .def("__repr__", [](const T& t) {
        return "FloorTransition(" + std::to_string(t.from_floor) + " -> " + std::to_string(t.to_floor) + ", " +
               (t.kind == fl::TransitionKind::kElevator ? "elevator" : "stairs") + ", height_change_m=" +
               py::repr(py::float_(t.height_change_m)).cast<std::string>() + ", t_start_s=" +
               py::repr(py::float_(t.t_start_s)).cast<std::string>() + ", t_end_s=" +
               py::repr(py::float_(t.t_end_s)).cast<std::string>() + (t.tentative ? ", tentative" : "") + ")";
      });

  using E = fl::FloorEstimate;
  py::class_<E>(m, "FloorEstimate", "The estimator's answer for one sample.")
      .def_readonly("status", &E::status, "SampleStatus")
      .def_readonly("state", &E::state, "FloorState after this sample")
      .def_readonly("floor", &E::floor, "current floor id, None on stairs or while unknown")
      .def_readonly("filtered_pa", &E::filtered_pa, "[Pa] the low-passed pressure")
      .def_readonly("variance_pa2", &E::variance_pa2, "[Pa^2] variance of the window")
      .def_readonly("transition", &E::transition, "FloorTransition ended by this sample, or None");

  using S = fl::FloorEstimatorStats;
  py::class_<S>(m, "FloorEstimatorStats", "Counts since construction or reset().")
      .def_readonly("accepted", &S::accepted)
      .def_readonly("rejected_not_finite", &S::rejected_not_finite)
      .def_readonly("rejected_out_of_range", &S::rejected_out_of_range)
      .def_readonly("rejected_time", &S::rejected_time)
      .def_readonly("stuck", &S::stuck)
      .def_readonly("gaps", &S::gaps)
      .def_readonly("transitions", &S::transitions)
      .def_readonly("returns_to_same_floor", &S::returns_to_same_floor)
      .def_readonly("slow_changes", &S::slow_changes)
      .def_readonly("floors_refused", &S::floors_refused);

  py::class_<fl::FloorGaussian>(m, "FloorGaussian", "One floor of the mixture.")
      .def_readonly("id", &fl::FloorGaussian::id)
      .def_readonly("mean_pa", &fl::FloorGaussian::mean_pa, "[Pa] drift-corrected mean pressure")
      .def_readonly("weight_s", &fl::FloorGaussian::weight_s, "[s] steady time seen")
      .def_property_readonly("variance_pa2", &fl::FloorGaussian::variance_pa2, "[Pa^2]");

  using B = fl::BarometricFloorEstimator;
  py::class_<B>(m, "BarometricFloorEstimator",
                "Paper 001's barometric Gaussian-mixture floor estimator, O(1) per sample. Per-sample problems "
                "(NaN, backwards time) are rejected and counted, never raised.")
      .def(py::init<const P&>(), py::arg("params") = P{}, "Raises travkit.Error when params.validate() does.")
      .def("reset", &B::reset)
      .def("update", &B::update, py::arg("t_s"), py::arg("pressure_pa"), "One sample: time [s], pressure [Pa].")
      .def(
          "update_many",
          [](B& estimator, const py::handle& t, const py::handle& p) {
            auto [times, pressures] = samples(t, p, "BarometricFloorEstimator.update_many", "pressure_pa");
            const auto n = times.size();
            py::array_t<int> floor(n);
            py::array_t<std::uint8_t> state(n);
            py::array_t<double> filtered(n);
            std::vector<fl::FloorTransition> transitions;
            {
              const double* ts = times.data();
              const double* ps = pressures.data();
              int* f = floor.mutable_data();
              std::uint8_t* s = state.mutable_data();
              double* fp = filtered.mutable_data();
              py::gil_scoped_release release;
              for (py::ssize_t i = 0; i < n; ++i) {
                const fl::FloorEstimate e = estimator.update(ts[i], ps[i]);
                f[i] = e.floor.value_or(-1);
                s[i] = static_cast<std::uint8_t>(e.state);
                fp[i] = e.filtered_pa;
                if (e.transition) transitions.push_back(*e.transition);
              }
            }
            py::dict out;
            out["floor"] = floor;
            out["state"] = state;
            out["filtered_pa"] = filtered;
            out["transitions"] = transitions;
            return out;
          },
          py::arg("t_s"), py::arg("pressure_pa"),
          "Feeds whole arrays (time [s], pressure [Pa]); returns a dict: floor (int32 per sample, -1 for none), "
          "state (uint8 FloorState values), filtered_pa (float64), transitions (list of FloorTransition). The GIL "
          "is released while it runs.")
      .def("finish", &B::finish, "Ends the data: the transition in progress, tentative, or None.")
      .def_property_readonly("params", &B::params)
      .def_property_readonly("state", &B::state)
      .def_property_readonly("floor", &B::floor)
      .def_property_readonly("stats", &B::stats)
      .def_property_readonly("floors", [](const B& b) { return b.mixture().floors(); }, "list of FloorGaussian")
      .def_property_readonly("noise_sigma_pa", &B::noise_sigma_pa, "[Pa]")
      .def_property_readonly("drift_pa", &B::drift_pa, "[Pa]")
      .def_property_readonly("vertical_speed_mps", &B::vertical_speed_mps, "[m/s] up positive")
      .def("height_above_first_m", &B::height_above_first_m, py::arg("floor_id"), "[m]");
}

void bind_elevator(py::module_& m) {
  using E = fl::ElevatorParams;
  ParamsClass<E>(m, "ElevatorParams", "Parameters of the elevator-ride detector (vertical acceleration).")
      .field("smoothing_cutoff_hz", &E::smoothing_cutoff_hz, "[Hz] cut-off of the two cascaded low-passes that show the pulses, in (0, 5]")
      .field("baseline_time_constant_s", &E::baseline_time_constant_s, "[s] how fast the resting value is learned between rides, in [1, 600]")
      .field("activity_cutoff_hz", &E::activity_cutoff_hz, "[Hz] activity is the RMS of the acceleration above this cut-off: it keeps the 1.5-2.5 Hz of footsteps, not the slower flanks of a car's pulse, in (0, 20].")
      .field("activity_time_constant_s", &E::activity_time_constant_s, "[s] averaging time of the activity's square, in [0.1, 10]")
      .field("max_activity_mps2", &E::max_activity_mps2, "[m/s^2] RMS activity above which the user is moving, not standing in a car: walking gives 1-2, a standing user with a 0.02-0.05 sensor noise 0.05.")
      .field("pulse_threshold_mps2", &E::pulse_threshold_mps2, "[m/s^2] smoothed |a| above this is an acceleration pulse, > 0")
      .field("min_pulse_s", &E::min_pulse_s, "[s] a pulse must stay above the threshold this long (sitting down is shorter)")
      .field("max_pulse_s", &E::max_pulse_s, "[s] a longer one is a tilt or a bias step, not a car")
      .field("settle_s", &E::settle_s, "[s] quiet time after the deceleration pulse that ends a ride")
      .field("max_ride_s", &E::max_ride_s, "[s] a candidate longer than this is dropped")
      .field("min_ride_height_m", &E::min_ride_height_m, "[m] shorter displacements are not rides (standing up, a step)")
      .field("pretrigger_s", &E::pretrigger_s, "[s] acceleration kept before a pulse is seen, integrated once it is, in [1, 20]")
      .field("max_sample_rate_hz", &E::max_sample_rate_hz, "[Hz] sizes the pretrigger buffer; faster input shortens it, in [10, 10000]")
      .field("max_gap_s", &E::max_gap_s, "[s] a longer silence drops any ride in progress and restarts the filters")
      .field("stuck_after_s", &E::stuck_after_s, "[s] an unchanged reading this long means a stuck sensor; may be +inf")
      .field("max_abs_acceleration_mps2", &E::max_abs_acceleration_mps2, "[m/s^2] readings beyond +-this (8 g) are rejected")
      .field("baro_smoothing_cutoff_hz", &E::baro_smoothing_cutoff_hz, "[Hz] low-pass of the pressure compared at a ride's ends, in (0, 10]")
      .field("baro_tolerance_m", &E::baro_tolerance_m, "[m] allowed barometric minus inertial height, plus the ratio below, >= 0")
      .field("baro_tolerance_ratio", &E::baro_tolerance_ratio, "share of |height| added to baro_tolerance_m, in [0, 10]")
      .field("baro_max_age_s", &E::baro_max_age_s, "[s] pressure further than this from a ride's end is not used, in (0, 60]")
      .finish();
  using R = fl::ElevatorRide;
  py::class_<R>(m, "ElevatorRide", "One ride, reported on the sample that ends it.")
      .def_readonly("t_start_s", &R::t_start_s, "[s]")
      .def_readonly("t_end_s", &R::t_end_s, "[s]")
      .def_readonly("height_m", &R::height_m, "[m] up positive, from the acceleration")
      .def_readonly("barometric_height_m", &R::barometric_height_m, "[m] from the barometer, or None")
      .def("__repr__", [](const R& r) {
        return "ElevatorRide(height_m=" + py::repr(py::float_(r.height_m)).cast<std::string>() + ", t_start_s=" +
               py::repr(py::float_(r.t_start_s)).cast<std::string>() + ", t_end_s=" +
               py::repr(py::float_(r.t_end_s)).cast<std::string>() + ")";
      });
  using Est = fl::ElevatorEstimate;
  py::class_<Est>(m, "ElevatorEstimate", "The detector's answer for one sample.")
      .def_readonly("status", &Est::status)
      .def_readonly("phase", &Est::phase)
      .def_readonly("smoothed_mps2", &Est::smoothed_mps2, "[m/s^2]")
      .def_readonly("activity_mps2", &Est::activity_mps2, "[m/s^2]")
      .def_readonly("ride", &Est::ride, "ElevatorRide ended by this sample, or None");
  using St = fl::ElevatorStats;
  py::class_<St>(m, "ElevatorStats", "Counts since construction or reset().")
      .def_readonly("accepted", &St::accepted)
      .def_readonly("rejected", &St::rejected)
      .def_readonly("gaps", &St::gaps)
      .def_readonly("rides", &St::rides)
      .def_readonly("dropped_moving", &St::dropped_moving)
      .def_readonly("dropped_shape", &St::dropped_shape)
      .def_readonly("dropped_low", &St::dropped_low)
      .def_readonly("dropped_barometer", &St::dropped_barometer);
  using D = fl::ElevatorDetector;
  py::class_<D>(m, "ElevatorDetector", "Elevator rides from vertical acceleration, with a barometric cross-check.")
      .def(py::init<const E&>(), py::arg("params") = E{})
      .def("reset", &D::reset)
      .def("update", &D::update, py::arg("t_s"), py::arg("acc_z_mps2"),
           "One accelerometer sample: time [s], vertical specific force [m/s^2] (about +9.81 at rest).")
      .def("update_pressure", &D::update_pressure, py::arg("t_s"), py::arg("pressure_pa"),
           "One barometer sample [s], [Pa] for the cross-check.")
      .def(
          "update_many",
          [](D& detector, const py::handle& t, const py::handle& a) {
            auto [times, accelerations] = samples(t, a, "ElevatorDetector.update_many", "acc_z_mps2");
            std::vector<fl::ElevatorRide> rides;
            const double* ts = times.data();
            const double* as = accelerations.data();
            const auto n = times.size();
            {
              py::gil_scoped_release release;
              for (py::ssize_t i = 0; i < n; ++i) {
                const fl::ElevatorEstimate e = detector.update(ts[i], as[i]);
                if (e.ride) rides.push_back(*e.ride);
              }
            }
            return rides;
          },
          py::arg("t_s"), py::arg("acc_z_mps2"), "Feeds whole arrays; returns the list of ElevatorRide found.")
      .def_property_readonly("params", &D::params)
      .def_property_readonly("phase", &D::phase)
      .def_property_readonly("stats", &D::stats);
}

}  // namespace

void bind_floors(py::module_& m) {
  bind_enums(m);
  bind_estimator(m);
  bind_elevator(m);
  m.def("height_difference_m", &fl::height_difference_m, py::arg("from_pa"), py::arg("to_pa"),
        py::arg("temperature_k") = fl::kIndoorTemperatureK,
        "Hypsometric height [m] from pressure from_pa to to_pa [Pa] in an air column at temperature_k [K]; up positive.");
  m.def("pressure_at_height_pa", &fl::pressure_at_height_pa, py::arg("reference_pa"), py::arg("height_m"),
        py::arg("temperature_k") = fl::kIndoorTemperatureK, "[Pa] at height_m [m] above the reference pressure [Pa].");
  m.attr("INDOOR_TEMPERATURE_K") = fl::kIndoorTemperatureK;
}

}  // namespace travkit_python
