// SPDX-License-Identifier: BSD-3-Clause
// travkit.pff: the Point-cloud Fast Filter over numpy clouds and depth
// images, and the floor calibration that gives them their mounting. Every
// binding of the PFF block lives here; each class group has its own bind_*
// function, called from bind_pff.
#include <optional>
#include <string>

#include "common.hpp"
#include "pff_frames.hpp"
#include "travkit/pff/floor_calibration.hpp"
#include "travkit/pff/pff.hpp"

namespace travkit_python {

namespace {

using travkit::pff::DepthImageFilter;
using travkit::pff::Filter;
using travkit::pff::FrameStats;
using travkit::pff::PffParams;

std::optional<Eigen::Vector3f> gravity_from(const std::optional<Eigen::Vector3d>& gravity) {
  if (!gravity) return std::nullopt;
  return gravity->cast<float>();
}

void bind_params(py::module_& m) {
  py::enum_<travkit::pff::NoReturn>(m, "NoReturn", "What a beam with nothing in its angle bin reports.")
      .value("INFINITY", travkit::pff::NoReturn::kInfinity, "+inf: nothing within range_max (REP-117)")
      .value("RANGE_MAX_PLUS_ONE", travkit::pff::NoReturn::kRangeMaxPlusOne, "range_max_m + 1 m: finite, never an obstacle")
      .value("NAN", travkit::pff::NoReturn::kNaN, "NaN: no valid measurement");
  py::enum_<travkit::pff::StairWallPolicy>(m, "StairWallPolicy",
                                            "Where a hole bin's virtual wall goes when no floor was seen before it.")
      .value("AT_FLOOR_CROSSING", travkit::pff::StairWallPolicy::kAtFloorCrossing,
             "where the rays to the hole points first cross the floor plane")
      .value("FIXED_DISTANCE", travkit::pff::StairWallPolicy::kFixedDistance, "at fixed_wall_distance_m (paper 000)");

  ParamsClass<PffParams> params(m, "PffParams",
                                "Parameters of the Point-cloud Fast Filter (paper 000, Sec. III). Heights are in the "
                                "base frame (z = 0 on the floor); distances and angles around its z axis.\n\n"
                                "    PffParams(robot_height_m=0.4, fov_deg=180.0, T_base_sensor=travkit.make_pose(0, 0, 0.45))");
  params.field("robot_height_m", &PffParams::robot_height_m, "h_r [m]: points above it cannot touch the robot, > 0")
      .property(
          "T_base_sensor", [](const PffParams& p) { return matrix_from_pose3(p.T_base_sensor); },
          [](PffParams& p, const Eigen::Matrix4d& T) { p.T_base_sensor = pose3_from_matrix(T, "PffParams.T_base_sensor"); },
          "4 x 4 sensor pose in the base frame; its z is the paper's h_f [m]")
      .field("floor_tolerance_m", &PffParams::floor_tolerance_m, "[m] points with -hole_depth_m <= z <= this are floor")
      .field("min_obstacle_height_m", &PffParams::min_obstacle_height_m,
             "[m] ground clearance: lower points are not obstacles, in [floor_tolerance_m, robot_height_m]")
      .field("hole_depth_m", &PffParams::hole_depth_m, "[m] points deeper than this below the floor are holes")
      .field("fov_deg", &PffParams::fov_deg, "theta [deg] in (0, 360], centred on +x of the base")
      .field("resolution_deg", &PffParams::resolution_deg, "R [deg] width of one angle bin, in (0, fov_deg]")
      .field("range_min_m", &PffParams::range_min_m, "[m] horizontal distance: nearer points are dropped")
      .field("range_max_m", &PffParams::range_max_m, "[m] horizontal distance: points at or beyond it are dropped")
      .field("detect_holes", &PffParams::detect_holes, "False skips the virtual-wall stage")
      .field("min_hole_points", &PffParams::min_hole_points, "hole points a bin needs before it gets a wall, >= 1")
      .field("ground_slope_deg", &PffParams::ground_slope_deg,
             "[deg] ground falling away this steeply from the bin's last floor return is ground, not a hole, in [0, 45)")
      .field("blind_hole_depth_m", &PffParams::blind_hole_depth_m,
             "[m] with no floor return before a hole, only points deeper than this make a wall, >= hole_depth_m")
      .field("skip_blind_zone_rays", &PffParams::skip_blind_zone_rays,
             "rays crossing the floor plane nearer than any floor return of the frame do not vote")
      .field("wall_policy", &PffParams::wall_policy, "StairWallPolicy without floor seen before the hole")
      .field("fixed_wall_distance_m", &PffParams::fixed_wall_distance_m,
             "[m] wall distance for FIXED_DISTANCE, in [range_min_m, range_max_m)")
      .field("no_return", &PffParams::no_return, "NoReturn: the range of an empty bin")
      .field("intensity_field", &PffParams::intensity_field,
             "structured-array field copied into the scan's intensities ('' = none)");
  params.finish()
      .def_static("with_sensor_height", &PffParams::with_sensor_height, py::arg("height_m"),
                  "Parameters for a sensor looking along +x at height_m [m] above the floor (h_f).")
      .def_property_readonly("sensor_height_m", &PffParams::sensor_height_m, "h_f [m], the z of T_base_sensor");

  py::class_<FrameStats>(m, "FrameStats", "What one frame did; each input point is counted once, by the first test it fails.")
      .def_readonly("input_points", &FrameStats::input_points)
      .def_readonly("dropped_invalid", &FrameStats::dropped_invalid, "NaN or inf coordinate (depth: 0, NaN or out of range)")
      .def_readonly("dropped_range", &FrameStats::dropped_range, "horizontal distance outside [range_min_m, range_max_m)")
      .def_readonly("dropped_height", &FrameStats::dropped_height, "above h_r, or in the ground-clearance band")
      .def_readonly("dropped_fov", &FrameStats::dropped_fov, "angle outside [-theta/2, theta/2]")
      .def_readonly("floor_points", &FrameStats::floor_points)
      .def_readonly("obstacle_points", &FrameStats::obstacle_points)
      .def_readonly("hole_points", &FrameStats::hole_points, "below the floor by more than hole_depth_m")
      .def_readonly("hole_bins", &FrameStats::hole_bins, "bins holding at least min_hole_points hole points")
      .def_readonly("wall_bins", &FrameStats::wall_bins, "bins whose range is a virtual wall")
      .def_readonly("walls_at_floor_border", &FrameStats::walls_at_floor_border,
                    "of wall_bins: at the last floor return before the hole")
      .def_readonly("walls_without_floor", &FrameStats::walls_without_floor,
                    "of wall_bins: no floor seen before a hole deeper than blind_hole_depth_m")
      .def_readonly("shallow_holes_ignored", &FrameStats::shallow_holes_ignored,
                    "hole bins with no floor seen and no point deeper than blind_hole_depth_m: no wall")
      .def_readonly("hole_points_on_slope", &FrameStats::hole_points_on_slope,
                    "points below the band within the ground slope allowance")
      .def_readonly("hole_points_in_blind_zone", &FrameStats::hole_points_in_blind_zone,
                    "points below the band whose rays crossed the floor nearer than any floor return")
      .def_readonly("filled_bins", &FrameStats::filled_bins, "bins with a range (obstacle or wall)")
      .def("as_dict", [](const FrameStats& s) {
        py::dict d;
        d["input_points"] = s.input_points;
        d["dropped_invalid"] = s.dropped_invalid;
        d["dropped_range"] = s.dropped_range;
        d["dropped_height"] = s.dropped_height;
        d["dropped_fov"] = s.dropped_fov;
        d["floor_points"] = s.floor_points;
        d["obstacle_points"] = s.obstacle_points;
        d["hole_points"] = s.hole_points;
        d["hole_bins"] = s.hole_bins;
        d["wall_bins"] = s.wall_bins;
        d["walls_at_floor_border"] = s.walls_at_floor_border;
        d["walls_without_floor"] = s.walls_without_floor;
        d["shallow_holes_ignored"] = s.shallow_holes_ignored;
        d["hole_points_on_slope"] = s.hole_points_on_slope;
        d["hole_points_in_blind_zone"] = s.hole_points_in_blind_zone;
        d["filled_bins"] = s.filled_bins;
        return d;
      })
      .def("__repr__", [](const py::object& self) {
        std::string text = "FrameStats(";
        bool first = true;
        for (const auto& item : self.attr("as_dict")().cast<py::dict>()) {
          text += (first ? "" : ", ") + std::string(py::str(item.first)) + "=" + std::string(py::str(item.second));
          first = false;
        }
        return text + ")";
      });

  py::enum_<travkit::pff::Band>(m, "Band", "Where stage 1 puts a point by its height in the base frame.")
      .value("INVALID", travkit::pff::Band::kInvalid)
      .value("ABOVE_ROBOT", travkit::pff::Band::kAboveRobot)
      .value("OBSTACLE", travkit::pff::Band::kObstacle)
      .value("CLEARANCE", travkit::pff::Band::kClearance)
      .value("FLOOR", travkit::pff::Band::kFloor)
      .value("HOLE", travkit::pff::Band::kHole);

  py::enum_<travkit::pff::WallReason>(m, "WallReason", "What the stair rule decided for one beam.")
      .value("NONE", travkit::pff::WallReason::kNone, "not a hole bin")
      .value("FLOOR_BORDER", travkit::pff::WallReason::kFloorBorder, "wall at the last floor return before the hole")
      .value("NO_FLOOR_FIXED", travkit::pff::WallReason::kNoFloorFixed,
             "no floor before a deep hole: wall at fixed_wall_distance_m")
      .value("NO_FLOOR_CROSSING", travkit::pff::WallReason::kNoFloorCrossing,
             "no floor before a deep hole: wall where its rays cross the floor plane")
      .value("SHALLOW_IGNORED", travkit::pff::WallReason::kShallowIgnored,
             "hole bin with no floor before it and nothing deeper than blind_hole_depth_m: no wall")
      .value("OBSTACLE_NEARER", travkit::pff::WallReason::kObstacleNearer, "a wall was due but an obstacle is nearer");
}

/// Per beam, the WallReason values of the last frame as a read-only uint8 view.
template <class AnyFilter>
py::array wall_reasons_of(const py::object& self) {
  const auto& reasons = self.cast<const AnyFilter&>().wall_reasons();
  static_assert(sizeof(travkit::pff::WallReason) == 1, "WallReason is one byte");
  return view_of(reinterpret_cast<const std::uint8_t*>(reasons.data()), {py::ssize_t(reasons.size())}, self);
}

void bind_filter(py::module_& m) {
  m.attr("NO_POINT") = travkit::pff::BinAccumulator::kNoPoint;
  m.attr("VIRTUAL_WALL") = travkit::pff::BinAccumulator::kVirtualWall;

  py::class_<Filter>(m, "Filter",
                     "The Point-cloud Fast Filter: one pass over a cloud into a LaserScan in the scan frame (the "
                     "base's axes, origin on the floor under the sensor). It owns its buffers: frames up to a "
                     "size seen before allocate nothing in C++.")
      .def(py::init<const PffParams&>(), py::arg("params") = PffParams{},
           "Raises travkit.Error when params.validate() does.")
      .def(
          "process",
          [](Filter& filter, const py::handle& points, const std::optional<Eigen::Vector3d>& gravity, double stamp) {
            const std::optional<Eigen::Vector3f> g = gravity_from(gravity);
            if (!filter.params().intensity_field.empty()) {
              // Intensities come from a named field: the structured array is
              // read as the PointCloud2 buffer it is, in place.
              const py::array array = py::reinterpret_borrow<py::array>(points);
              const travkit::PointCloud2Layout layout = layout_of_structured(array, "Filter.process");
              const travkit::PointCloud2View view(layout, static_cast<const std::uint8_t*>(array.data()),
                                                  std::size_t(array.nbytes()));
              py::gil_scoped_release release;
              process_frame(filter, view, stamp, g);
            } else {
              const CloudArg cloud = cloud_from_numpy(points, "Filter.process");
              py::gil_scoped_release release;
              cloud.visit([&](const auto& view) -> const travkit::LaserScan& {
                return process_frame(filter, view, stamp, g);
              });
            }
            return filter.scan();
          },
          py::arg("points"), py::arg("gravity") = py::none(), py::arg("stamp") = 0.0,
          "Filters one cloud into a new LaserScan stamped `stamp` [s].\n\n"
          "points: float32 or float64 array (N, >= 3) of x, y, z [m] in the sensor frame (read in place, any "
          "strides), or a structured array with x, y, z fields. NaN and inf points are skipped and counted in "
          "stats.dropped_invalid.\n"
          "gravity: accelerometer reading at rest in the sensor frame (pointing up, any unit): levels the cloud "
          "first. Raises travkit.Error for a zero or non-finite vector. The GIL is released while it runs.")
      .def_property_readonly("params", &Filter::params)
      .def_property_readonly("scan", &Filter::scan, "A copy of the last scan")
      .def_property_readonly("stats", &Filter::stats, "FrameStats of the last frame")
      .def("scan_vector", [](const Filter& f) { return array_from_vector(f.scan_vector()); },
           "The paper's ScanVector of the last scan (float32)")
      .def_property_readonly(
          "winners",
          [](const py::object& self) {
            const auto& w = self.cast<const Filter&>().winners();
            return view_of(w.data(), {py::ssize_t(w.size())}, self);
          },
          "uint32 per beam: index of the input point that gave its range, or NO_POINT / VIRTUAL_WALL. A read-only "
          "view, overwritten by the next process()")
      .def_property_readonly("wall_reasons", &wall_reasons_of<Filter>,
                             "uint8 per beam: the WallReason of the stair rule, a read-only view overwritten by the "
                             "next process()")
      .def_property_readonly("T_base_scan", [](const Filter& f) { return f.T_base_scan().matrix(); },
                             "4 x 4 pose of the scan frame in the base frame (the sensor's footprint)")
      .def(
          "classify",
          [](const Filter& filter, const py::handle& points) {
            const CloudArg cloud = cloud_from_numpy(points, "Filter.classify");
            const auto n = py::ssize_t(cloud.size());
            py::array_t<float> base({n, py::ssize_t(3)});
            py::array_t<std::uint8_t> band(n);
            py::array_t<std::uint32_t> bin(n);
            float* b = base.mutable_data();
            std::uint8_t* bd = band.mutable_data();
            std::uint32_t* bn = bin.mutable_data();
            {
              py::gil_scoped_release release;
              cloud.visit([&](const auto& view) {
                travkit::for_each_point(view, [&](std::size_t i, float x, float y, float z) {
                  const Filter::Classified c = filter.classify(x, y, z);
                  b[3 * i] = c.base.x();
                  b[3 * i + 1] = c.base.y();
                  b[3 * i + 2] = c.base.z();
                  bd[i] = static_cast<std::uint8_t>(c.band);
                  bn[i] = c.bin;
                });
              });
            }
            return py::make_tuple(base, band, bin);
          },
          py::arg("points"),
          "Stage 1 alone, for pictures: (base_xyz float32 (N, 3) [m], band uint8 (N,) of Band values, bin uint32 "
          "(N,), 2**32 - 1 outside the scan), with the transform of the last frame.");

  py::class_<DepthImageFilter>(m, "DepthImageFilter",
                               "PFF straight from a depth image, per-pixel rays and bins precomputed. "
                               "params.T_base_sensor is the pose of the camera's optical frame (z forward, x "
                               "right, y down).")
      .def(py::init<const PffParams&, const travkit::sensors::PinholeIntrinsics&>(), py::arg("params"),
           py::arg("intrinsics"), "Raises travkit.Error when params or intrinsics fail validate().")
      .def(
          "process",
          [](DepthImageFilter& filter, const py::array& depth, const std::optional<Eigen::Vector3d>& gravity,
             double stamp) {
            if (depth.ndim() != 2) {
              throw py::type_error("DepthImageFilter.process: depth must be a 2D (height, width) image, got " +
                                   std::to_string(depth.ndim()) + " dimensions");
            }
            const bool is_u16 = depth.dtype().is(py::dtype::of<std::uint16_t>());
            if (!is_u16 && !depth.dtype().is(py::dtype::of<float>())) {
              throw py::type_error("DepthImageFilter.process: depth must be uint16 (units of depth_scale) or float32 "
                                   "[m], got " + text_of(depth.dtype()));
            }
            // Rows must be contiguous for the C++ filter; only a strided image is copied.
            const py::array image = is_u16 ? py::array(py::array_t<std::uint16_t, py::array::c_style>::ensure(depth))
                                           : py::array(py::array_t<float, py::array::c_style>::ensure(depth));
            const auto height = std::size_t(image.shape(0)), width = std::size_t(image.shape(1));
            const std::optional<Eigen::Vector3f> g = gravity_from(gravity);
            {
              py::gil_scoped_release release;
              if (is_u16) {
                process_depth(filter, static_cast<const std::uint16_t*>(image.data()), width, height, stamp, g);
              } else {
                process_depth(filter, static_cast<const float*>(image.data()), width, height, stamp, g);
              }
            }
            return filter.scan();
          },
          py::arg("depth"), py::arg("gravity") = py::none(), py::arg("stamp") = 0.0,
          "Filters one depth image (height, width) of the intrinsics' size into a new LaserScan.\n\n"
          "depth: uint16 in units of intrinsics.depth_scale (millimetres for 0.001) or float32 [m]; read in place "
          "when C-contiguous. Raises travkit.Error when the size differs from the intrinsics. gravity: "
          "accelerometer reading in the optical frame (levels the image). The GIL is released while it runs.")
      .def_property_readonly("params", &DepthImageFilter::params)
      .def_property_readonly("scan", &DepthImageFilter::scan, "A copy of the last scan")
      .def_property_readonly("stats", &DepthImageFilter::stats, "FrameStats of the last frame")
      .def_property_readonly(
          "winners",
          [](const py::object& self) {
            const auto& w = self.cast<const DepthImageFilter&>().winners();
            return view_of(w.data(), {py::ssize_t(w.size())}, self);
          },
          "uint32 per beam: row-major pixel index that gave its range, or NO_POINT / VIRTUAL_WALL")
      .def_property_readonly("wall_reasons", &wall_reasons_of<DepthImageFilter>,
                             "uint8 per beam: the WallReason of the stair rule")
      .def_property_readonly("T_base_scan", [](const DepthImageFilter& f) { return f.T_base_scan().matrix(); },
                             "4 x 4 pose of the scan frame in the base frame");

  m.def("to_scan_vector",
        [](const travkit::LaserScan& scan, float resolution_deg) {
          return array_from_vector(travkit::pff::to_scan_vector(scan, resolution_deg));
        },
        py::arg("scan"), py::arg("resolution_deg"), "The paper's ScanVector of a scan (float32).");
}

using travkit::pff::FloorCalibrationParams;
using travkit::pff::FloorCalibrator;
using travkit::pff::FloorPlane;
using travkit::pff::FloorTracker;
using travkit::pff::FloorTrackerParams;

/// A sensor-frame direction given as a 3-vector of any numbers.
Eigen::Vector3f direction_from(const Eigen::Vector3d& v) { return v.cast<float>(); }

/// A depth image as the C++ calibrator reads it: uint16 or float32, rows contiguous.
template <class Visit>
auto with_depth_image(const py::array& depth, const char* who, Visit&& visit) {
  if (depth.ndim() != 2) {
    throw py::type_error(std::string(who) + ": depth must be a 2D (height, width) image, got " +
                         std::to_string(depth.ndim()) + " dimensions");
  }
  const bool is_u16 = depth.dtype().is(py::dtype::of<std::uint16_t>());
  if (!is_u16 && !depth.dtype().is(py::dtype::of<float>())) {
    throw py::type_error(std::string(who) + ": depth must be uint16 (units of depth_scale) or float32 [m], got " +
                         text_of(depth.dtype()));
  }
  const py::array image = is_u16 ? py::array(py::array_t<std::uint16_t, py::array::c_style>::ensure(depth))
                                 : py::array(py::array_t<float, py::array::c_style>::ensure(depth));
  const auto height = std::size_t(image.shape(0)), width = std::size_t(image.shape(1));
  if (is_u16) return visit(static_cast<const std::uint16_t*>(image.data()), width, height);
  return visit(static_cast<const float*>(image.data()), width, height);
}

void bind_floor_calibration(py::module_& m) {
  ParamsClass<FloorCalibrationParams> params(
      m, "FloorCalibrationParams",
      "Where to look for the floor in a frame and how to fit it; directions in the sensor frame, distances in "
      "metres, angles in degrees.");
  params
      .property(
          "up_in_sensor", [](const FloorCalibrationParams& p) { return Eigen::Vector3d(p.up_in_sensor.cast<double>()); },
          [](FloorCalibrationParams& p, const Eigen::Vector3d& v) { p.up_in_sensor = direction_from(v); },
          "roughly up in the sensor frame: (0, 0, 1) for an upright LiDAR, (0, -1, 0) for an optical frame")
      .property(
          "forward_in_sensor",
          [](const FloorCalibrationParams& p) { return Eigen::Vector3d(p.forward_in_sensor.cast<double>()); },
          [](FloorCalibrationParams& p, const Eigen::Vector3d& v) { p.forward_in_sensor = direction_from(v); },
          "the sensor direction that becomes the base's +x once levelled: (1, 0, 0) or (0, 0, 1) for an optical frame")
      .field("max_tilt_deg", &FloorCalibrationParams::max_tilt_deg, "[deg] largest angle of the floor's normal from up")
      .field("gravity_tolerance_deg", &FloorCalibrationParams::gravity_tolerance_deg,
             "[deg] with a gravity vector, the normal lies this close to it")
      .field("min_height_m", &FloorCalibrationParams::min_height_m, "[m] the floor is at least this far below")
      .field("max_height_m", &FloorCalibrationParams::max_height_m, "[m] and at most this far")
      .field("min_range_m", &FloorCalibrationParams::min_range_m, "[m] nearer points are not used")
      .field("max_range_m", &FloorCalibrationParams::max_range_m, "[m] farther points are not used")
      .field("inlier_distance_m", &FloorCalibrationParams::inlier_distance_m, "[m] a point this close supports a plane")
      .field("iterations", &FloorCalibrationParams::iterations, "RANSAC hypotheses")
      .field("max_samples", &FloorCalibrationParams::max_samples, "points the fit uses at most")
      .field("lowest_plane_share", &FloorCalibrationParams::lowest_plane_share,
             "a lower parallel plane with this share of the best plane's support is the floor")
      .field("min_inliers", &FloorCalibrationParams::min_inliers, "fewer supporting points is no floor")
      .field("seed", &FloorCalibrationParams::seed, "RANSAC draws: the same cloud and seed give the same plane");
  params.finish();

  py::class_<FloorPlane>(m, "FloorPlane",
                         "The floor plane n . p + offset = 0 in the sensor frame (n up, unit) and what it means for "
                         "PFF: the sensor's height, roll and pitch, and the fit's quality.")
      .def_readonly("found", &FloorPlane::found)
      .def_property_readonly("normal", [](const FloorPlane& f) { return Eigen::Vector3d(f.normal.cast<double>()); },
                             "unit normal in the sensor frame, pointing up")
      .def_readonly("offset_m", &FloorPlane::offset_m, "[m] the plane's offset (= height_m)")
      .def_readonly("height_m", &FloorPlane::height_m, "[m] the sensor above the floor: PFF's h_f")
      .def_readonly("roll_deg", &FloorPlane::roll_deg, "[deg] against the nominal mounting, right side down > 0")
      .def_readonly("pitch_deg", &FloorPlane::pitch_deg, "[deg] against the nominal mounting, nose down > 0")
      .def_readonly("tilt_deg", &FloorPlane::tilt_deg, "[deg] angle between the normal and the nominal up")
      .def_readonly("inliers", &FloorPlane::inliers, "points within inlier_distance_m of the plane")
      .def_readonly("candidates", &FloorPlane::candidates, "points the fit looked at")
      .def_readonly("inlier_share", &FloorPlane::inlier_share, "inliers / candidates")
      .def_readonly("rms_m", &FloorPlane::rms_m, "[m] RMS distance of the inliers")
      .def(
          "T_base_sensor",
          [](const FloorPlane& f, const Eigen::Vector3d& forward, double yaw_rad) {
            return Eigen::Matrix4d(f.T_base_sensor(direction_from(forward), yaw_rad).matrix());
          },
          py::arg("forward_in_sensor"), py::arg("yaw_rad") = 0.0,
          "4 x 4 levelled sensor pose for PffParams.T_base_sensor (origin on the floor under the sensor)")
      .def("__repr__", [](const FloorPlane& f) {
        if (!f.found) return std::string("FloorPlane(found=False, candidates=") + std::to_string(f.candidates) + ")";
        return "FloorPlane(height_m=" + std::to_string(f.height_m) + ", roll_deg=" + std::to_string(f.roll_deg) +
               ", pitch_deg=" + std::to_string(f.pitch_deg) + ", inliers=" + std::to_string(f.inliers) + " of " +
               std::to_string(f.candidates) + ", rms_m=" + std::to_string(f.rms_m) + ")";
      });

  py::class_<FloorCalibrator>(m, "FloorCalibrator",
                              "Finds the floor in one frame: RANSAC (MSAC scores) over near-horizontal planes below "
                              "the sensor, the lowest well-supported one, refined by least squares.")
      .def(py::init<const FloorCalibrationParams&>(), py::arg("params") = FloorCalibrationParams{},
           "Raises travkit.Error when params.validate() does.")
      .def(
          "fit",
          [](FloorCalibrator& c, const py::handle& points, const std::optional<Eigen::Vector3d>& gravity) {
            const CloudArg cloud = cloud_from_numpy(points, "FloorCalibrator.fit");
            const std::optional<Eigen::Vector3f> g = gravity_from(gravity);
            py::gil_scoped_release release;
            return cloud.visit([&](const auto& view) { return c.fit(view, g); });
          },
          py::arg("points"), py::arg("gravity") = py::none(),
          "The floor of a cloud (float32/float64 (N, >= 3) or structured x, y, z, in place). gravity: an "
          "accelerometer at rest in the sensor frame (pointing up): the normal is looked for near it. The GIL is "
          "released while it runs.")
      .def(
          "fit_depth",
          [](FloorCalibrator& c, const py::array& depth, const travkit::sensors::PinholeIntrinsics& k,
             const std::optional<Eigen::Vector3d>& gravity) {
            const std::optional<Eigen::Vector3f> g = gravity_from(gravity);
            return with_depth_image(depth, "FloorCalibrator.fit_depth", [&](const auto* pixels, std::size_t w, std::size_t h) {
              py::gil_scoped_release release;
              return c.fit_depth(pixels, w, h, k, g);
            });
          },
          py::arg("depth"), py::arg("intrinsics"), py::arg("gravity") = py::none(),
          "The floor of a depth image (uint16 in units of depth_scale, or float32 [m]) in the camera's optical "
          "frame: set up_in_sensor (0, -1, 0) and forward_in_sensor (0, 0, 1) in the params.")
      .def_property_readonly("params", &FloorCalibrator::params);

  m.def(
      "calibrate_floor",
      [](const py::handle& points, const FloorCalibrationParams& p, const std::optional<Eigen::Vector3d>& gravity) {
        FloorCalibrator calibrator(p);
        const CloudArg cloud = cloud_from_numpy(points, "calibrate_floor");
        const std::optional<Eigen::Vector3f> g = gravity_from(gravity);
        py::gil_scoped_release release;
        return cloud.visit([&](const auto& view) { return calibrator.fit(view, g); });
      },
      py::arg("points"), py::arg("params") = FloorCalibrationParams{}, py::arg("gravity") = py::none(),
      "One-shot FloorCalibrator(params).fit(points, gravity).");
  m.def(
      "with_floor",
      [](const PffParams& p, const FloorPlane& f, const Eigen::Vector3d& forward, double yaw_rad) {
        return travkit::pff::with_floor(p, f, direction_from(forward), yaw_rad);
      },
      py::arg("params"), py::arg("floor"), py::arg("forward_in_sensor"), py::arg("yaw_rad") = 0.0,
      "PffParams with T_base_sensor from a found floor (unchanged when none was found).");

  ParamsClass<FloorTrackerParams> tracker_params(m, "FloorTrackerParams",
                                                 "How FloorTracker follows the floor over frames.");
  tracker_params.field("calibration", &FloorTrackerParams::calibration, "FloorCalibrationParams of the full fits")
      .field("band_m", &FloorTrackerParams::band_m, "[m] points this close to the last plane feed the update")
      .field("smoothing", &FloorTrackerParams::smoothing, "share of each frame's fit in the estimate, in (0, 1]")
      .field("min_support_share", &FloorTrackerParams::min_support_share,
             "below this share of the last full fit's inliers the floor is searched again")
      .field("max_step_deg", &FloorTrackerParams::max_step_deg, "[deg] a larger jump of the normal is not believed")
      .field("max_step_m", &FloorTrackerParams::max_step_m, "[m] a larger jump of the height is not believed")
      .field("lost_frames", &FloorTrackerParams::lost_frames, "consecutive lost frames before a full fit");
  tracker_params.finish();

  py::class_<FloorTracker>(m, "FloorTracker",
                           "Keeps the floor current over frames: one pass per frame near the last plane, a full fit "
                           "when it is lost.")
      .def(py::init<const FloorTrackerParams&>(), py::arg("params") = FloorTrackerParams{})
      .def(
          "update",
          [](FloorTracker& t, const py::handle& points) {
            const CloudArg cloud = cloud_from_numpy(points, "FloorTracker.update");
            py::gil_scoped_release release;
            return cloud.visit([&](const auto& view) { return t.update(view); });
          },
          py::arg("points"), "Updates the estimate with one cloud and returns it (found is False until a first fit).")
      .def_property_readonly("plane", &FloorTracker::plane)
      .def_property_readonly("full_fits", &FloorTracker::full_fits)
      .def_property_readonly("frames", &FloorTracker::frames);
}

}  // namespace

void bind_pff(py::module_& m) {
  bind_params(m);
  bind_filter(m);
  bind_floor_calibration(m);
}

}  // namespace travkit_python
