// SPDX-License-Identifier: BSD-3-Clause
// travkit.pff: the Point-cloud Fast Filter over numpy clouds and depth
// images. Every binding of the PFF block lives here; a new PFF class (such
// as floor calibration, issue 16) gets its own bind_* function below, called
// from bind_pff.
#include <optional>
#include <string>

#include "common.hpp"
#include "pff_frames.hpp"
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
      .def_property_readonly("T_base_scan", [](const DepthImageFilter& f) { return f.T_base_scan().matrix(); },
                             "4 x 4 pose of the scan frame in the base frame");

  m.def("to_scan_vector",
        [](const travkit::LaserScan& scan, float resolution_deg) {
          return array_from_vector(travkit::pff::to_scan_vector(scan, resolution_deg));
        },
        py::arg("scan"), py::arg("resolution_deg"), "The paper's ScanVector of a scan (float32).");
}

}  // namespace

void bind_pff(py::module_& m) {
  bind_params(m);
  bind_filter(m);
}

}  // namespace travkit_python
