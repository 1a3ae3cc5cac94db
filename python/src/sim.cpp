// SPDX-License-Identifier: BSD-3-Clause
// travkit.sim: scenes with ground truth and simulated VLP-16 and depth
// camera, so tests and notebooks can make clouds and images.
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "travkit/sim/depth_camera_sim.hpp"
#include "travkit/sim/noise.hpp"
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/primitives.hpp"
#include "travkit/sim/sales_floor_scene.hpp"
#include "travkit/sim/scene.hpp"
#include "travkit/sim/scene_info.hpp"
#include "travkit/sim/vlp16_sim.hpp"

namespace travkit_python {

namespace {

namespace sm = travkit::sim;

/// The structured dtype of a simulated VLP-16 return, as LidarPoint lays it out.
py::dtype lidar_point_dtype() {
  py::dict spec;
  spec["names"] = py::make_tuple("x", "y", "z", "intensity", "ring", "azimuth_rad");
  spec["formats"] = py::make_tuple("<f4", "<f4", "<f4", "<f4", "<u2", "<f4");
  spec["offsets"] = py::make_tuple(offsetof(sm::LidarPoint, x), offsetof(sm::LidarPoint, y),
                                   offsetof(sm::LidarPoint, z), offsetof(sm::LidarPoint, intensity),
                                   offsetof(sm::LidarPoint, ring), offsetof(sm::LidarPoint, azimuth_rad));
  spec["itemsize"] = sizeof(sm::LidarPoint);
  return py::dtype::from_args(spec);
}

void bind_scene(py::module_& m) {
  py::class_<sm::Rect>(m, "Rect", "An axis-aligned rectangle [m].")
      .def(py::init([](double x_min, double x_max, double y_min, double y_max) {
             return sm::Rect{x_min, x_max, y_min, y_max};
           }),
           py::arg("x_min"), py::arg("x_max"), py::arg("y_min"), py::arg("y_max"))
      .def_readwrite("x_min", &sm::Rect::x_min, "[m]")
      .def_readwrite("x_max", &sm::Rect::x_max, "[m]")
      .def_readwrite("y_min", &sm::Rect::y_min, "[m]")
      .def_readwrite("y_max", &sm::Rect::y_max, "[m]")
      .def_property_readonly("area", &sm::Rect::area, "[m^2]");
  py::enum_<sm::SurfaceKind>(m, "SurfaceKind")
      .value("OBSTACLE", sm::SurfaceKind::kObstacle)
      .value("WALKABLE", sm::SurfaceKind::kWalkable);

  py::class_<sm::Scene>(m, "Scene", "Planes, boxes and cylinders with exact ray casting and ground-truth queries.")
      .def(py::init<>())
      .def("add_plane",
           [](sm::Scene& s, double z, const std::vector<sm::Rect>& holes) { return s.add_plane({z, holes}); },
           py::arg("z") = 0.0, py::arg("holes") = std::vector<sm::Rect>{},
           "A horizontal plane at height z [m] with rectangular holes; returns its id.")
      .def("add_box",
           [](sm::Scene& s, const Eigen::Vector3d& min_m, const Eigen::Vector3d& max_m, sm::SurfaceKind kind) {
             return s.add_box(sm::Box::axis_aligned(min_m, max_m), kind);
           },
           py::arg("min_m"), py::arg("max_m"), py::arg("kind") = sm::SurfaceKind::kObstacle,
           "An axis-aligned box between two corners [m]; returns its id.")
      .def("add_rotated_box",
           [](sm::Scene& s, const Eigen::Vector3d& center_m, const Eigen::Vector3d& half_extents_m, double yaw_rad) {
             return s.add_box(sm::Box::rotated_z(center_m, half_extents_m, yaw_rad));
           },
           py::arg("center_m"), py::arg("half_extents_m"), py::arg("yaw_rad"), "An upright box turned by yaw [rad].")
      .def("add_cylinder",
           [](sm::Scene& s, const Eigen::Vector2d& center_m, double radius_m, double z_min_m, double z_max_m) {
             return s.add_cylinder({center_m, radius_m, z_min_m, z_max_m});
           },
           py::arg("center_m"), py::arg("radius_m"), py::arg("z_min_m"), py::arg("z_max_m"),
           "A vertical cylinder [m]; returns its id.")
      .def("__len__", &sm::Scene::size)
      .def("cast",
           [](const sm::Scene& s, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              double max_range_m) -> std::optional<py::tuple> {
             const auto hit = s.cast(sm::Ray{origin, direction.normalized()}, max_range_m);
             if (!hit) return std::nullopt;
             return py::make_tuple(hit->distance, hit->point, hit->object_id);
           },
           py::arg("origin"), py::arg("direction"), py::arg("max_range_m"),
           "(distance [m], point [m], object id) of the first hit, or None.")
      .def("is_occupied", &sm::Scene::is_occupied, py::arg("point_m"), "True inside a solid.")
      .def("floor_height", &sm::Scene::floor_height, py::arg("x"), py::arg("y"),
           "[m] height of the walkable surface under (x, y), or None over a hole.");

  py::class_<sm::SceneWithInfo>(m, "SceneWithInfo", "A ready scene with what an experiment needs to know.")
      .def_readonly("scene", &sm::SceneWithInfo::scene)
      .def_readonly("name", &sm::SceneWithInfo::name)
      .def_readonly("area", &sm::SceneWithInfo::area, "Rect of the floor inside the walls [m]")
      .def_readonly("robot_start", &sm::SceneWithInfo::robot_start, "a free Pose2 on the floor")
      .def_readonly("description", &sm::SceneWithInfo::description);
  m.def("fig6_static_scene", &sm::fig6_static_scene, "Paper 000's Fig. 6 scene.");
  m.def("office_scene", &sm::office_scene, "The Fig. 7 office.");
  m.def("stairs_scene", &sm::stairs_scene, "The Fig. 8 stairs.");
  m.def("sales_floor_scene", &sm::sales_floor_scene, "The 17 m x 12 m sales floor.");
  m.def("free_floor_area", &sm::free_floor_area, py::arg("scene"), py::arg("area"), py::arg("z_low"), py::arg("z_high"),
        py::arg("cell") = 0.05, py::arg("require_level_floor") = true,
        "Ground-truth free floor area [m^2] of `area`, sampled on cells of side `cell` [m].");
}

void bind_simulated_sensors(py::module_& m) {
  using N = sm::RangeNoise;
  ParamsClass<N>(m, "RangeNoise", "Range noise of a simulated sensor.")
      .field("enabled", &N::enabled, "False: ranges pass unchanged and nothing drops out")
      .field("sigma_m", &N::sigma_m, "[m] constant Gaussian sigma, >= 0")
      .field("sigma_quadratic_per_m", &N::sigma_quadratic_per_m, "[1/m] k of the k r^2 term, >= 0")
      .field("dropout_probability", &N::dropout_probability, "chance a return is lost, in [0, 1)")
      .finish();

  py::class_<sm::Vlp16Simulator>(m, "Vlp16Simulator", "A simulated VLP-16: one ray per (column, laser), seeded noise.")
      .def(py::init<const travkit::sensors::Vlp16Geometry&, const travkit::sensors::Vlp16Params&, const N&,
                    std::uint64_t>(),
           py::arg("geometry") = travkit::sensors::Vlp16Geometry::default_geometry(),
           py::arg("params") = travkit::sensors::Vlp16Params{}, py::arg("noise") = N{}, py::arg("seed") = 1)
      .def("simulate",
           [](sm::Vlp16Simulator& sim, const sm::Scene& scene, const Eigen::Matrix4d& T_world_sensor) {
             const travkit::Pose3d pose = pose3_from_matrix(T_world_sensor, "Vlp16Simulator.simulate");
             auto* points = new std::vector<sm::LidarPoint>();
             py::capsule owner(points, [](void* p) { delete static_cast<std::vector<sm::LidarPoint>*>(p); });
             {
               py::gil_scoped_release release;
               sim.simulate(scene, pose, *points);
             }
             return py::array(lidar_point_dtype(), {py::ssize_t(points->size())}, {}, points->data(), owner);
           },
           py::arg("scene"), py::arg("T_world_sensor"),
           "One revolution from the 4 x 4 sensor pose: a structured array (x, y, z [m] in the sensor frame, "
           "intensity, ring, azimuth_rad), hits only. The GIL is released.")
      .def_property_readonly("columns", &sm::Vlp16Simulator::columns);

  py::class_<sm::DepthCameraSimulator>(m, "DepthCameraSimulator", "A simulated pinhole depth camera, seeded noise.")
      .def(py::init<const travkit::sensors::PinholeIntrinsics&, const N&, std::uint64_t>(), py::arg("intrinsics"),
           py::arg("noise") = N{}, py::arg("seed") = 1)
      .def("render",
           [](sm::DepthCameraSimulator& sim, const sm::Scene& scene, const Eigen::Matrix4d& T_world_optical) {
             const travkit::Pose3d pose = pose3_from_matrix(T_world_optical, "DepthCameraSimulator.render");
             std::vector<float> depth;
             {
               py::gil_scoped_release release;
               sim.render(scene, pose, depth);
             }
             const auto& k = sim.intrinsics();
             return array_from_vector(std::move(depth), {py::ssize_t(k.height), py::ssize_t(k.width)});
           },
           py::arg("scene"), py::arg("T_world_optical"),
           "float32 (height, width) depth [m] along the optical axis, NaN where nothing is hit.")
      .def("render_mm",
           [](sm::DepthCameraSimulator& sim, const sm::Scene& scene, const Eigen::Matrix4d& T_world_optical) {
             const travkit::Pose3d pose = pose3_from_matrix(T_world_optical, "DepthCameraSimulator.render_mm");
             std::vector<std::uint16_t> depth;
             {
               py::gil_scoped_release release;
               sim.render_mm(scene, pose, depth);
             }
             const auto& k = sim.intrinsics();
             return array_from_vector(std::move(depth), {py::ssize_t(k.height), py::ssize_t(k.width)});
           },
           py::arg("scene"), py::arg("T_world_optical"), "uint16 (height, width) depth in depth_scale units, 0 = none.");
  m.def("world_optical_from_body",
        [](const Eigen::Matrix4d& T_world_body) {
          return sm::world_optical_from_body(pose3_from_matrix(T_world_body, "world_optical_from_body")).matrix();
        },
        py::arg("T_world_body"), "T_world_optical of a camera whose body pose (x forward, z up) is given.");
}

}  // namespace

void bind_sim(py::module_& m) {
  bind_scene(m);
  bind_simulated_sensors(m);
}

}  // namespace travkit_python
