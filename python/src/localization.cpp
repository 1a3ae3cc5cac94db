// SPDX-License-Identifier: BSD-3-Clause
// travkit.localization: AMCL on an occupancy grid (particles as numpy) and
// the EKF with the bundled unicycle and range-bearing models.
#include <string>

#include "common.hpp"
#include "travkit/localization/amcl.hpp"
#include "travkit/localization/chi_square.hpp"
#include "travkit/localization/ekf.hpp"
#include "travkit/localization/models/range_bearing_measurement.hpp"
#include "travkit/localization/models/unicycle_model.hpp"
#include "travkit/mapping/occupancy_grid.hpp"

namespace travkit_python {

namespace {

namespace lo = travkit::localization;

void bind_amcl_params(py::module_& m) {
  py::enum_<lo::MotionModel>(m, "MotionModel", "Odometry model of the particles.")
      .value("DIFFERENTIAL", lo::MotionModel::kDifferential)
      .value("OMNI", lo::MotionModel::kOmni);
  using O = lo::OdometryNoise;
  ParamsClass<O>(m, "OdometryNoise", "Noise of the odometry motion model (Probabilistic Robotics, Table 5.6).")
      .field("alpha1", &O::alpha1, "[rad^2/rad^2] rotation noise from rotation")
      .field("alpha2", &O::alpha2, "[rad^2/m^2] rotation noise from translation")
      .field("alpha3", &O::alpha3, "[m^2/m^2] translation noise from translation")
      .field("alpha4", &O::alpha4, "[m^2/rad^2] translation noise from rotation")
      .finish();
  using L = lo::LikelihoodFieldParams;
  ParamsClass<L>(m, "LikelihoodFieldParams", "The likelihood-field beam model.")
      .field("z_hit", &L::z_hit, "weight of the Gaussian around obstacles, in [0, 1]")
      .field("z_rand", &L::z_rand, "weight of random readings, uniform over [0, max_range_m], in [0, 1]")
      .field("sigma_hit_m", &L::sigma_hit_m, "[m] standard deviation of the hit Gaussian, > 0. It stands for the range noise of an indoor LiDAR (1-3 cm) plus how far the map's walls may sit from where the scans put them: cell quantisation (0.05 m cells) and the error of the poses the map was built from. 0.2 (ROS amcl) blurs the field more than a 0.05 m map needs, which leaves the posterior wider than the map is accurate.")
      .field("max_distance_m", &L::max_distance_m, "[m] distance-transform cap: farther end points (and those off the map) count as this far, > 0")
      .field("max_range_m", &L::max_range_m, "[m] readings at or beyond min(this, scan.range_max) are 'no return' and skipped, > 0")
      .field("max_beams", &L::max_beams, "beams used per scan, spread evenly over it; 0 uses all")
      .field("beam_exponent", &L::beam_exponent, "Exponent of each beam's p(z) in a particle's weight (Amcl applies it), in (0, 1]. The beams of one scan are not independent (one map error or unmapped object shows in neighbouring beams alike), and the full product lets a single scan collapse the particle set onto whichever particle happens to fit best, which makes global localisation fail; 0.2 weighs 60 beams as if 12 were independent. 1 is Table 6.3's product.")
      .finish();
  using A = lo::AmclParams;
  ParamsClass<A>(m, "AmclParams", "Adaptive Monte Carlo localization (KLD sampling, augmented MCL).")
      .field("min_particles", &A::min_particles, "fewest particles, >= 1")
      .field("max_particles", &A::max_particles, "most particles (also the count of a global start), >= min_particles")
      .field("kld_err", &A::kld_err, "err: largest KL divergence to the true posterior, > 0")
      .field("kld_z", &A::kld_z, "z: upper 1 - delta standard normal quantile (2.326: delta = 0.01), > 0")
      .field("bin_xy_m", &A::bin_xy_m, "[m] KLD histogram bin side in x and y, > 0")
      .field("bin_yaw_rad", &A::bin_yaw_rad, "[rad] KLD histogram bin width in yaw, > 0")
      .field("global_start_candidates", &A::global_start_candidates, "Poses scored per particle at the first scan after a global start, the best kept (Amcl::initialize_global), >= 1; 1 is the book's plain uniform start. Costs that many times one update, once.")
      .field("alpha_slow", &A::alpha_slow, "decay of the long-term average likelihood, in [0, 1)")
      .field("alpha_fast", &A::alpha_fast, "decay of the short-term average, in [0, 1); 0 = no random particles")
      .field("recovery_min_p", &A::recovery_min_p, "Random particles are drawn only when p = 1 - w_fast / w_slow exceeds this, in [0, 1), and then as a share (p - recovery_min_p) / (1 - recovery_min_p) of the set. The book's 0 lets the everyday jitter of w_fast around w_slow (p ~ 0.001) seed single random particles that, on a large map with look-alike places, grow into a wrong mode. On real logs the fit also swings with the surroundings (down to 0.16 of its average on the museum log tests/data/laser2d/fhw-corrected.log.gz, where visitors block half the beams, while tracking within 0.2 m): there 0.9 tracks and 0.05 loses the robot, while a simulated 0.6 m wheel slip needs the low value to recover (soak_amcl). See docs/localization.md, 'On real logs'.")
      .field("converged_cluster_weight", &A::converged_cluster_weight, "Share of the particle weight the heaviest cluster must hold for LocalizationState::kConverged, in (0, 1].")
      .field("see_through_margin_m", &A::see_through_margin_m, "[m] how far past a mapped obstacle a beam must end to count as seeing through it (AmclUpdateStats::see_through), > 0: beyond the sensor model's noise and the map's cell.")
      .field("see_through_alpha", &A::see_through_alpha, "Decay of the running average of see_through, in (0, 1].")
      .field("recovery_see_through", &A::recovery_see_through, "Random particles are drawn only while that average is at least this, in [0, 1]: a fit that drops while the beams agree with the map at the estimate is people or clutter in front of the sensor, not a wrong pose. 0 draws on the fit alone, as the book does.")
      .field("recovery_local_share", &A::recovery_local_share, "Share of the random particles drawn around the estimate, N(estimate, diag(recovery_local_std_m^2, .., recovery_local_std_rad^2)), rather than uniformly over free space, in [0, 1]: a wheel slip or a short kidnapping is found again near where the filter was.")
      .field("recovery_local_std_m", &A::recovery_local_std_m, "[m], > 0")
      .field("recovery_local_std_rad", &A::recovery_local_std_rad, "[rad], > 0")
      .field("recovery_candidates", &A::recovery_candidates, "Each random particle drawn over free space is the best of this many uniform draws, scored on the current scan, in [1, 1000]; 1 is the book's plain uniform draw.")
      .field("retry_fit_ratio", &A::retry_fit_ratio, "When the best particle fits the scan worse than this share of its long-term average (w_best < retry_fit_ratio w_slow), the update draws the motion again from the same particles with retry_noise_scale times the odometry noise (in standard deviation), and keeps that draw when its best particle fits at least retry_min_gain times better and at least retry_min_fit of the long-term average: a turn the wheels did not report (25 deg between two scans of a real log) is found at once. A crowd lowers the fit of every draw alike, so the wide draw is not kept there. In [0, 1]; 0 never retries.")
      .field("retry_noise_scale", &A::retry_noise_scale, "see retry_fit_ratio, in [1, 100]")
      .field("retry_min_gain", &A::retry_min_gain, "see retry_fit_ratio, >= 1")
      .field("retry_min_fit", &A::retry_min_fit, "see retry_fit_ratio, in [0, 10]")
      .field("update_min_distance_m", &A::update_min_distance_m, "[m] odometry travel that triggers an update, >= 0")
      .field("update_min_angle_rad", &A::update_min_angle_rad, "[rad] odometry rotation that triggers an update, >= 0. Between updates the pose is the last estimate moved on by odometry, and odometry is worst in turns (wheels slip as they skid), so this bounds the yaw error a user sees. ROS amcl's pi/6 saved CPU on the machines of its day; an update here costs well under 1 ms.")
      .field("max_odometry_step_m", &A::max_odometry_step_m, "[m] longest odometry travel between two filter runs that is taken as motion, > update_min_distance_m. Updates run every update_min_distance_m, so a longer increment is an odometry reset or a corrupt reading, not a drive: it is rejected (AmclStatus::kOdometryJump) and the odometry is re-anchored at the new pose, so the filter carries on from there.")
      .field("motion_model", &A::motion_model, "MotionModel: DIFFERENTIAL or OMNI odometry")
      .field("odometry_noise", &A::odometry_noise, "OdometryNoise: alpha1..alpha4 of the motion model")
      .field("likelihood", &A::likelihood, "LikelihoodFieldParams of the beam model")
      .finish();
}

void bind_amcl(py::module_& m) {
  py::enum_<lo::AmclStatus>(m, "AmclStatus", "What the last update() did.")
      .value("UPDATED", lo::AmclStatus::kUpdated)
      .value("MOTION_ONLY", lo::AmclStatus::kMotionOnly)
      .value("BELOW_MOTION_THRESHOLD", lo::AmclStatus::kBelowMotionThreshold)
      .value("NOT_INITIALIZED", lo::AmclStatus::kNotInitialized)
      .value("ODOMETRY_REJECTED", lo::AmclStatus::kOdometryRejected)
      .value("ODOMETRY_JUMP", lo::AmclStatus::kOdometryJump)
      .value("SCAN_REJECTED", lo::AmclStatus::kScanRejected)
      .value("SCAN_OUT_OF_ORDER", lo::AmclStatus::kScanOutOfOrder);
  py::enum_<lo::LocalizationState>(m, "LocalizationState", "What a user can do with the estimate.")
      .value("NOT_INITIALIZED", lo::LocalizationState::kNotInitialized)
      .value("CONVERGED", lo::LocalizationState::kConverged)
      .value("AMBIGUOUS", lo::LocalizationState::kAmbiguous)
      .value("LOST", lo::LocalizationState::kLost);
  py::class_<lo::Pose2Estimate>(m, "Pose2Estimate", "A planar pose estimate with its covariance.")
      .def_readonly("stamp", &lo::Pose2Estimate::stamp, "[s]")
      .def_readonly("pose", &lo::Pose2Estimate::pose, "Pose2 of the base in the map frame")
      .def_readonly("covariance", &lo::Pose2Estimate::covariance, "3 x 3 over (x [m], y [m], yaw [rad])");
  using U = lo::AmclUpdateStats;
  py::class_<U>(m, "AmclUpdateStats", "What the last filter run did.")
      .def_readonly("particles", &U::particles)
      .def_readonly("beams_used", &U::beams_used)
      .def_readonly("kld_bins", &U::kld_bins)
      .def_readonly("random_particles", &U::random_particles)
      .def_readonly("effective_particles", &U::effective_particles)
      .def_readonly("w_avg", &U::w_avg, "[1/m]")
      .def_readonly("w_best", &U::w_best, "[1/m]")
      .def_readonly("clusters", &U::clusters)
      .def_readonly("cluster_weight", &U::cluster_weight);

  py::class_<lo::Amcl>(m, "Amcl", "Adaptive Monte Carlo localization on an occupancy grid.")
      .def(py::init([](const travkit::mapping::OccupancyGrid& map, const lo::AmclParams& params, std::uint64_t seed) {
             return lo::Amcl(map, params, seed);
           }),
           py::arg("map"), py::arg("params") = lo::AmclParams{}, py::arg("seed") = 1,
           "Builds the likelihood field of `map` (an OccupancyGrid); seeded, so runs repeat. Raises travkit.Error "
           "for bad params.")
      .def(py::init([](const ArrayGrid& map, const lo::AmclParams& params, std::uint64_t seed) {
             return lo::Amcl(map, params, seed);
           }),
           py::arg("map"), py::arg("params") = lo::AmclParams{}, py::arg("seed") = 1, "The same on an ArrayGrid.")
      .def("initialize", &lo::Amcl::initialize, py::arg("mean"), py::arg("covariance"),
           "Particles drawn around mean (Pose2) with a 3 x 3 covariance over (x [m], y [m], yaw [rad]).")
      .def("initialize_global", &lo::Amcl::initialize_global, "Particles over the free space (global localization).")
      .def("force_update", &lo::Amcl::force_update, "The next update() runs whatever the motion thresholds say.")
      .def("update",
           [](lo::Amcl& amcl, const travkit::Pose2& odometry, const travkit::LaserScan& scan,
              const travkit::Pose2& T_base_sensor) {
             py::gil_scoped_release release;
             return amcl.update(odometry, scan, T_base_sensor);
           },
           py::arg("odometry"), py::arg("scan"), py::arg("T_base_sensor") = travkit::Pose2{},
           "One odometry pose (Pose2 in the odometry frame) and scan; True when the filter ran (see last_status). "
           "The GIL is released.")
      .def_property_readonly("last_status", &lo::Amcl::last_status)
      .def_property_readonly("state", &lo::Amcl::state)
      .def_property_readonly("estimate", &lo::Amcl::estimate, "Pose2Estimate of the base in the map frame")
      .def_property_readonly("last_update", &lo::Amcl::last_update, "AmclUpdateStats")
      .def_property_readonly("rejected_updates", &lo::Amcl::rejected_updates)
      .def("particles",
           [](const lo::Amcl& amcl) {
             const auto& p = amcl.particles();
             py::array_t<double> out({py::ssize_t(p.size()), py::ssize_t(4)});
             auto o = out.mutable_unchecked<2>();
             for (std::size_t k = 0; k < p.size(); ++k) {
               const auto i = py::ssize_t(k);
               o(i, 0) = p[k].pose.x;
               o(i, 1) = p[k].pose.y;
               o(i, 2) = p[k].pose.yaw;
               o(i, 3) = p[k].weight;
             }
             return out;
           },
           "float64 (N, 4): x [m], y [m], yaw [rad], weight of every particle (a new array)");
}

void bind_ekf(py::module_& m) {
  using Unicycle = lo::models::UnicycleModel;
  using RangeBearing = lo::models::RangeBearingMeasurement<3>;
  py::enum_<lo::EkfStatus>(m, "EkfStatus", "Whether an EKF step was applied.")
      .value("OK", lo::EkfStatus::kOk)
      .value("REJECTED_TIME_STEP", lo::EkfStatus::kRejectedTimeStep)
      .value("REJECTED_NON_FINITE", lo::EkfStatus::kRejectedNonFinite)
      .value("REJECTED_SINGULAR", lo::EkfStatus::kRejectedSingular)
      .value("REJECTED_GATE", lo::EkfStatus::kRejectedGate);
  ParamsClass<Unicycle>(m, "UnicycleModel",
                        "Planar unicycle (x, y, yaw) driven by measured speed and yaw rate (the reference model).")
      .field("speed_sigma", &Unicycle::speed_sigma, "[m/s] standard deviation of the measured v, >= 0")
      .field("yaw_rate_sigma", &Unicycle::yaw_rate_sigma, "[rad/s] standard deviation of the measured omega, >= 0")
      .finish();
  py::class_<lo::EkfUpdateResult<2>>(m, "EkfUpdateResult2", "Result of a two-dimensional measurement update.")
      .def_readonly("status", &lo::EkfUpdateResult<2>::status)
      .def_readonly("mahalanobis_squared", &lo::EkfUpdateResult<2>::mahalanobis_squared)
      .def_readonly("innovation", &lo::EkfUpdateResult<2>::innovation)
      .def_readonly("innovation_covariance", &lo::EkfUpdateResult<2>::innovation_covariance)
      .def("accepted", &lo::EkfUpdateResult<2>::accepted);
  py::class_<lo::Ekf<3>>(m, "PlanarEkf",
                         "The EKF over a planar state (x [m], y [m], yaw [rad]) with the unicycle process model and "
                         "range-bearing landmark measurements.")
      .def(py::init<const Eigen::Vector3d&, const Eigen::Matrix3d&>(), py::arg("x0"), py::arg("P0"),
           "Raises travkit.Error when x0 or P0 is not finite or P0 not symmetric positive definite.")
      .def_property_readonly("state", &lo::Ekf<3>::state)
      .def_property_readonly("covariance", &lo::Ekf<3>::covariance)
      .def_property_readonly("rejected_predictions", &lo::Ekf<3>::rejected_predictions)
      .def_property_readonly("rejected_updates", &lo::Ekf<3>::rejected_updates)
      .def("predict",
           [](lo::Ekf<3>& ekf, const Unicycle& model, double dt, const Eigen::Vector2d& u) {
             return ekf.predict(model, dt, u);
           },
           py::arg("model"), py::arg("dt"), py::arg("u"), "Propagates over dt [s] with u = (v [m/s], omega [rad/s]).")
      .def("update_range_bearing",
           [](lo::Ekf<3>& ekf, const Eigen::Vector2d& landmark, const Eigen::Vector2d& z, const Eigen::Matrix2d& R,
              double gate) {
             RangeBearing model;
             model.landmark = landmark;
             return ekf.update(model, z, R, gate);
           },
           py::arg("landmark"), py::arg("z"), py::arg("R"), py::arg("gate") = std::numeric_limits<double>::infinity(),
           "Corrects with z = (range [m], bearing [rad]) to a landmark [m] with covariance R; gate bounds the "
           "squared Mahalanobis distance (e.g. mahalanobis_squared_gate(2, 0.99)).");
  m.def("mahalanobis_squared_gate", &lo::mahalanobis_squared_gate, py::arg("dimensions"), py::arg("probability"),
        "The chi-square quantile for a gate on the squared Mahalanobis distance.");
}

}  // namespace

void bind_localization(py::module_& m) {
  bind_amcl_params(m);
  bind_amcl(m);
  bind_ekf(m);
}

}  // namespace travkit_python
