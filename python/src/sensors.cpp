// SPDX-License-Identifier: BSD-3-Clause
// travkit.sensors: spherical/Cartesian maths over numpy arrays, the
// VLP-16, pinhole depth cameras and the stepper-motor LiDAR's scan plan.
#include <string>

#include "common.hpp"
#include "travkit/sensors/depth_camera.hpp"
#include "travkit/sensors/spherical.hpp"
#include "travkit/sensors/stepper_lidar.hpp"
#include "travkit/sensors/vlp16.hpp"

namespace travkit_python {

namespace {

namespace s = travkit::sensors;
using RowsXd = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Accessors take ids and rings below 16 as a precondition: checked here,
/// where a Python caller can pass anything.
std::size_t checked_laser(std::size_t index) {
  if (index >= s::kVlp16Lasers) throw py::index_error("laser id or ring " + std::to_string(index) + " must be < 16");
  return index;
}

/// Applies `f` to every row of an (N, 3) float64 array, giving (N, 3).
template <class F>
py::array_t<double> map_rows(const py::handle& values, const char* who, const char* what, F&& f) {
  const RowsXd in = rows_of(values, 3, who, what);
  RowsXd out(in.rows(), 3);
  for (Eigen::Index i = 0; i < in.rows(); ++i) out.row(i) = f(in(i, 0), in(i, 1), in(i, 2)).transpose();
  return py::cast(out);
}

void bind_spherical(py::module_& m) {
  m.def("to_cartesian_polar",
        [](const py::handle& rtp) {
          return map_rows(rtp, "to_cartesian_polar", "r_theta_phi", [](double r, double theta, double phi) {
            return s::to_cartesian_polar(r, theta, phi);
          });
        },
        py::arg("r_theta_phi"),
        "Paper 004 Eq. 1 over rows (r [m], theta from +z [rad], phi [rad]) of an (N, 3) array: x, y, z [m].");
  m.def("from_cartesian_polar",
        [](const py::handle& xyz) {
          return map_rows(xyz, "from_cartesian_polar", "xyz", [](double x, double y, double z) {
            const auto p = s::from_cartesian_polar(Eigen::Vector3d(x, y, z));
            return Eigen::Vector3d(p.r, p.theta_from_z, p.phi);
          });
        },
        py::arg("xyz"), "Rows x, y, z [m] to (r [m], theta from +z [rad], phi [rad]); NaN rows for non-finite input.");
  m.def("to_cartesian_elevation",
        [](const py::handle& rea) {
          return map_rows(rea, "to_cartesian_elevation", "r_elevation_azimuth", [](double r, double el, double az) {
            return s::to_cartesian_elevation(r, el, az);
          });
        },
        py::arg("r_elevation_azimuth"),
        "The LiDAR convention over rows (r [m], elevation above x-y [rad], azimuth [rad]): x, y, z [m].");
  m.def("from_cartesian_elevation",
        [](const py::handle& xyz) {
          return map_rows(xyz, "from_cartesian_elevation", "xyz", [](double x, double y, double z) {
            const auto p = s::from_cartesian_elevation(Eigen::Vector3d(x, y, z));
            return Eigen::Vector3d(p.r, p.elevation, p.azimuth);
          });
        },
        py::arg("xyz"), "Rows x, y, z [m] to (r [m], elevation [rad], azimuth [rad]).");
}

void bind_vlp16(py::module_& m) {
  ParamsClass<s::Vlp16Params>(m, "Vlp16Params", "Runtime settings of a Velodyne VLP-16.")
      .field("azimuth_resolution_deg", &s::Vlp16Params::azimuth_resolution_deg,
             "[deg] between firings of one laser, in [0.1, 0.4]")
      .field("range_min_m", &s::Vlp16Params::range_min_m, "[m] closer returns are invalid, in [0, range_max_m)")
      .field("range_max_m", &s::Vlp16Params::range_max_m, "[m] in (range_min_m, 131.07]")
      .field("rotation_hz", &s::Vlp16Params::rotation_hz, "[Hz] spin rate, in [5, 20]")
      .finish();
  m.attr("VLP16_LASERS") = s::kVlp16Lasers;
  m.def("azimuth_columns", &s::azimuth_columns, py::arg("params"), "Firings of one laser per revolution.");
  m.def("points_per_revolution", &s::points_per_revolution, py::arg("params"), "Points in one revolution.");

  py::class_<s::Vlp16Geometry>(m, "Vlp16Geometry",
                               "The 16 beams of a VLP-16 in the sensor frame, by laser id (firing order); rings "
                               "are the lasers sorted by elevation, ring 0 the lowest.")
      .def_static("default_geometry", &s::Vlp16Geometry::default_geometry, "The nominal angles, no offsets.")
      .def_static("from_calibration_yaml", &s::Vlp16Geometry::from_calibration_yaml, py::arg("text"),
                  "Parses a velodyne_pointcloud / nebula VLP16.yaml text; raises travkit.Error naming the line.")
      .def("elevation_rad", [](const s::Vlp16Geometry& g, std::size_t id) { return g.elevation_rad(checked_laser(id)); },
           py::arg("laser_id"), "[rad] elevation of a laser above the x-y plane")
      .def("ring_of_laser", [](const s::Vlp16Geometry& g, std::size_t id) { return g.ring_of_laser(checked_laser(id)); },
           py::arg("laser_id"))
      .def("laser_of_ring", [](const s::Vlp16Geometry& g, std::size_t r) { return g.laser_of_ring(checked_laser(r)); },
           py::arg("ring"))
      .def_property_readonly("distance_resolution_m", &s::Vlp16Geometry::distance_resolution_m, "[m]")
      .def("direction",
           [](const s::Vlp16Geometry& g, std::size_t id, float azimuth_rad) {
             return g.direction(checked_laser(id), azimuth_rad);
           },
           py::arg("laser_id"), py::arg("azimuth_rad"),
           "Unit direction (float32, sensor frame) of a laser fired at azimuth_rad [rad], counter-clockwise from +x");
}

void bind_pinhole(py::module_& m) {
  using K = s::PinholeIntrinsics;
  ParamsClass<K>(m, "PinholeIntrinsics",
                 "A pinhole depth camera in its optical frame (z forward, x right, y down); pixel centres at "
                 "integer (u, v); depth is z along the optical axis.")
      .field("fx", &K::fx, "[px] focal length along u, > 0")
      .field("fy", &K::fy, "[px] focal length along v, > 0")
      .field("cx", &K::cx, "[px] principal point, in [-0.5, width - 0.5]")
      .field("cy", &K::cy, "[px] principal point, in [-0.5, height - 0.5]")
      .field("width", &K::width, "[px] >= 1")
      .field("height", &K::height, "[px] >= 1")
      .field("depth_scale", &K::depth_scale, "[m per unit] of integer depth images (0.001 for mm), > 0")
      .field("range_min_m", &K::range_min_m, "[m] nearer depths are invalid, in [0, range_max_m)")
      .field("range_max_m", &K::range_max_m, "[m] farther depths are invalid, finite")
      .finish();
  m.def("astra_preset", &s::astra_preset, "Orbbec Astra: 640 x 480, 60 x 49.5 deg, millimetres, 0.6-8 m.");
  m.def("kinect_preset", &s::kinect_preset, "Kinect v1 through OpenNI: fx = fy = 525, (320, 240), mm, 0.5-5 m.");
  m.def("from_openni_xml", &s::from_openni_xml, py::arg("text"), py::arg("width") = 640, py::arg("height") = 480,
        "Intrinsics from the <depth> block of an OpenNI / PCL grabber XML text.");
  m.def("horizontal_fov_rad", &s::horizontal_fov_rad, py::arg("intrinsics"), "[rad] edge to edge");
  m.def("vertical_fov_rad", &s::vertical_fov_rad, py::arg("intrinsics"), "[rad] edge to edge");
  m.def("T_body_optical", [] { return s::T_body_optical().matrix(); },
        "4 x 4 pose of the optical frame (z forward, x right, y down) in the camera body frame (x forward, z up).");
  m.def("back_project",
        [](const K& intrinsics, const py::array& depth) {
          if (depth.ndim() != 2) throw py::type_error("back_project: depth must be a 2D (height, width) image");
          const s::DepthRays rays(intrinsics);
          std::vector<Eigen::Vector3f> cloud;
          const auto h = std::size_t(depth.shape(0)), w = std::size_t(depth.shape(1));
          if (depth.dtype().is(py::dtype::of<std::uint16_t>())) {
            const auto image = py::array_t<std::uint16_t, py::array::c_style>::ensure(depth);
            py::gil_scoped_release release;
            s::back_project(rays, image.data(), w, h, cloud);
          } else if (depth.dtype().is(py::dtype::of<float>())) {
            const auto image = py::array_t<float, py::array::c_style>::ensure(depth);
            py::gil_scoped_release release;
            s::back_project(rays, image.data(), w, h, cloud);
          } else {
            throw py::type_error("back_project: depth must be uint16 or float32, got " + text_of(depth.dtype()));
          }
          std::vector<float> flat(3 * cloud.size());
          for (std::size_t i = 0; i < cloud.size(); ++i) {
            flat[3 * i] = cloud[i].x();
            flat[3 * i + 1] = cloud[i].y();
            flat[3 * i + 2] = cloud[i].z();
          }
          return array_from_vector(std::move(flat), {py::ssize_t(h), py::ssize_t(w), 3});
        },
        py::arg("intrinsics"), py::arg("depth"),
        "Organised cloud (height, width, 3) float32 [m] in the optical frame; invalid depths give NaN points.");
}

void bind_stepper(py::module_& m) {
  using P = s::StepperLidarParams;
  ParamsClass<P>(m, "StepperLidarParams", "Paper 004's scanner: a 1D LiDAR on two stepper motors.")
      .field("full_step_deg", &P::full_step_deg, "[deg] motor full step, in (0, 90]")
      .field("microstepping", &P::microstepping, "microsteps per full step: 1, 2, 4, 8 or 16")
      .field("azimuth_steps", &P::azimuth_steps, "readings per azimuth sweep")
      .field("elevation_steps", &P::elevation_steps, "readings per elevation sweep")
      .field("azimuth_span_deg", &P::azimuth_span_deg, "[deg] in (0, 360]")
      .field("elevation_span_deg", &P::elevation_span_deg, "[deg] in (0, 180]")
      .field("azimuth_start_deg", &P::azimuth_start_deg, "[deg] phi of column 0")
      .field("elevation_start_deg", &P::elevation_start_deg, "[deg] theta from +z of step 0")
      .field("range_min_m", &P::range_min_m, "[m]")
      .field("range_max_m", &P::range_max_m, "[m]")
      .field("reading_time_s", &P::reading_time_s, "[s] one distance reading, > 0")
      .field("step_settle_s", &P::step_settle_s, "[s] per reading for stepping and settling, >= 0")
      .finish();
  py::class_<s::ScanPlan>(m, "ScanPlan", "What a stepper scan costs and gives.")
      .def_readonly("readings", &s::ScanPlan::readings)
      .def_readonly("scan_time_s", &s::ScanPlan::scan_time_s, "[s]")
      .def_readonly("azimuth_resolution_deg", &s::ScanPlan::azimuth_resolution_deg, "[deg]")
      .def_readonly("elevation_resolution_deg", &s::ScanPlan::elevation_resolution_deg, "[deg]")
      .def("__repr__", [](const s::ScanPlan& p) {
        return "ScanPlan(readings=" + std::to_string(p.readings) + ", scan_time_s=" +
               py::repr(py::float_(p.scan_time_s)).cast<std::string>() + ")";
      });
  m.def("plan_scan", &s::plan_scan, py::arg("params"), "Readings, time [s] and resolutions of a scan.");
  py::class_<s::StepperLidar>(m, "StepperLidar", "The scanner with validated parameters.")
      .def(py::init<const P&>(), py::arg("params"))
      .def_property_readonly("params", &s::StepperLidar::params)
      .def(
          "to_cartesian",
          [](const s::StepperLidar& lidar, const py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>& azimuth_step,
             const py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>& elevation_step,
             const py::array_t<float, py::array::c_style | py::array::forcecast>& range_m) {
            if (azimuth_step.size() != elevation_step.size() || azimuth_step.size() != range_m.size()) {
              throw py::type_error("StepperLidar.to_cartesian: the three arrays must have one size");
            }
            const auto n = azimuth_step.size();
            py::array_t<float> out({n, py::ssize_t(3)});
            auto o = out.mutable_unchecked<2>();
            // forcecast made each a contiguous array of its type: flat reads.
            const std::uint32_t* a = azimuth_step.data();
            const std::uint32_t* e = elevation_step.data();
            const float* r = range_m.data();
            for (py::ssize_t i = 0; i < n; ++i) {
              const Eigen::Vector3f p = lidar.to_cartesian({a[i], e[i], r[i]});
              o(i, 0) = p.x();
              o(i, 1) = p.y();
              o(i, 2) = p.z();
            }
            return out;
          },
          py::arg("azimuth_step"), py::arg("elevation_step"), py::arg("range_m"),
          "Readings by Eq. 1 into the scanner frame (N, 3) float32 [m]; NaN outside the sweep or range.");
}

}  // namespace

void bind_sensors(py::module_& m) {
  bind_spherical(m);
  bind_vlp16(m);
  bind_pinhole(m);
  bind_stepper(m);
}

}  // namespace travkit_python
