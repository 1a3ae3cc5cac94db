// SPDX-License-Identifier: BSD-3-Clause
// travkit.mapping: occupancy grids with numpy views of their cells, scan
// and cloud insertion, map_server files, the traversable area.
#include <optional>
#include <string>

#include "common.hpp"
#include "travkit/mapping/cloud_insertion.hpp"
#include "travkit/mapping/map_file.hpp"
#include "travkit/mapping/occupancy_grid.hpp"
#include "travkit/mapping/scan_insertion.hpp"
#include "travkit/mapping/traversable_area.hpp"

namespace travkit_python {

namespace {

namespace mp = travkit::mapping;
using mp::OccupancyGrid;

py::array_t<std::uint8_t> states_of(const OccupancyGrid& grid) {
  py::array_t<std::uint8_t> out({py::ssize_t(grid.height()), py::ssize_t(grid.width())});
  auto o = out.mutable_unchecked<2>();
  for (int j = 0; j < grid.height(); ++j)
    for (int i = 0; i < grid.width(); ++i) o(j, i) = static_cast<std::uint8_t>(grid.state(i, j));
  return out;
}

void bind_grid(py::module_& m) {
  py::enum_<travkit::CellState>(m, "CellState", "What a cell is, by a grid's thresholds.")
      .value("UNKNOWN", travkit::CellState::kUnknown)
      .value("FREE", travkit::CellState::kFree)
      .value("OCCUPIED", travkit::CellState::kOccupied);

  ParamsClass<mp::LogOddsParams>(m, "LogOddsParams", "The inverse sensor model, as probabilities.")
      .field("hit", &mp::LogOddsParams::hit, "P(occupied | beam ends in the cell), in (0.5, 1)")
      .field("miss", &mp::LogOddsParams::miss, "P(occupied | beam passes through), in (0, 0.5)")
      .field("clamp_min", &mp::LogOddsParams::clamp_min, "lowest probability a cell can reach")
      .field("clamp_max", &mp::LogOddsParams::clamp_max, "highest probability a cell can reach")
      .field("occupied_threshold", &mp::LogOddsParams::occupied_threshold, "occupied above this probability")
      .field("free_threshold", &mp::LogOddsParams::free_threshold, "free below this probability")
      .finish();

  py::class_<ArrayGrid>(m, "ArrayGrid",
                        "A numpy occupancy image read in place as a grid: float32 (height, width) of P(occupied), "
                        "row j along +y from cell (0, 0), NaN unknown.")
      .def(py::init([](const py::handle& occupancy, double resolution_m, const travkit::Pose2& origin) {
             return array_grid(occupancy, resolution_m, origin, "ArrayGrid");
           }),
           py::arg("occupancy"), py::arg("resolution_m"), py::arg("origin") = travkit::Pose2{},
           "resolution_m: [m] cell side; origin: Pose2 of cell (0, 0)'s lower-left corner. Raises travkit.Error for "
           "a bad geometry.")
      .def_readonly("cells", &ArrayGrid::cells, "the float32 (height, width) array")
      .def_property_readonly("width", &ArrayGrid::width, "[cells]")
      .def_property_readonly("height", &ArrayGrid::height, "[cells]")
      .def_readonly("resolution", &ArrayGrid::resolution_m, "[m]")
      .def_readonly("origin", &ArrayGrid::origin_pose);

  py::class_<OccupancyGrid>(m, "OccupancyGrid",
                            "Log-odds cells with fixed bounds. Cell (i, j): i along the origin's +x (columns), j along "
                            "+y (rows); numpy arrays of it have shape (height, width), row j = cell row j.")
      .def(py::init<int, int, double, const travkit::Pose2&, const mp::LogOddsParams&>(), py::arg("width"),
           py::arg("height"), py::arg("resolution_m"), py::arg("origin") = travkit::Pose2{},
           py::arg("params") = mp::LogOddsParams{},
           "width, height [cells]; resolution_m [m]; origin: Pose2 of cell (0, 0)'s lower-left corner")
      .def_static(
          "from_probabilities",
          [](const py::handle& occupancy, double resolution_m, const travkit::Pose2& origin,
             const mp::LogOddsParams& params) {
            const ArrayGrid source = array_grid(occupancy, resolution_m, origin, "OccupancyGrid.from_probabilities");
            OccupancyGrid grid(source.width(), source.height(), resolution_m, origin, params);
            for (int j = 0; j < grid.height(); ++j)
              for (int i = 0; i < grid.width(); ++i) {
                const float p = source.occupancy(i, j);
                if (p >= 0.0f && p <= 1.0f) grid.set_probability(i, j, p);
              }
            return grid;
          },
          py::arg("occupancy"), py::arg("resolution_m"), py::arg("origin") = travkit::Pose2{},
          py::arg("params") = mp::LogOddsParams{},
          "A grid observed where `occupancy` (height, width) is in [0, 1] (clamped to the params' limits), unknown "
          "where it is NaN.")
      .def_property_readonly("width", &OccupancyGrid::width, "[cells] along origin +x")
      .def_property_readonly("height", &OccupancyGrid::height, "[cells] along origin +y")
      .def_property_readonly("resolution", &OccupancyGrid::resolution, "[m] cell side")
      .def_property_readonly("origin", &OccupancyGrid::origin, "Pose2 T_world_grid")
      .def_property_readonly("params", &OccupancyGrid::params)
      .def_property_readonly("ignored_updates", &OccupancyGrid::ignored_updates, "updates outside the grid so far")
      .def("contains", &OccupancyGrid::contains, py::arg("i"), py::arg("j"))
      .def("world_to_cell",
           [](const OccupancyGrid& g, double x, double y) -> std::optional<py::tuple> {
             const auto c = g.world_to_cell(x, y);
             if (!c) return std::nullopt;
             return py::make_tuple(c->x(), c->y());
           },
           py::arg("x"), py::arg("y"), "(i, j) of the cell holding world point (x, y) [m], or None outside")
      .def("cell_center", &OccupancyGrid::cell_center, py::arg("i"), py::arg("j"), "[m] world centre of cell (i, j)")
      .def("update_hit", &OccupancyGrid::update_hit, py::arg("i"), py::arg("j"), "Evidence for occupied; False outside")
      .def("update_miss", &OccupancyGrid::update_miss, py::arg("i"), py::arg("j"), "Evidence for free; False outside")
      .def("set_probability", &OccupancyGrid::set_probability, py::arg("i"), py::arg("j"), py::arg("p"))
      .def("state", [](const OccupancyGrid& g, int i, int j) {
             if (!g.contains(i, j)) throw py::index_error("OccupancyGrid.state: cell outside the grid");
             return g.state(i, j);
           }, py::arg("i"), py::arg("j"))
      .def_property_readonly(
          "log_odds",
          [](const py::object& self) {
            const auto& g = self.cast<const OccupancyGrid&>();
            return view_of(g.log_odds_data(), {g.height(), g.width()}, self);
          },
          "float32 (height, width) read-only view of the cells' log-odds (0 = prior 0.5)")
      .def_property_readonly(
          "observed",
          [](const py::object& self) {
            const auto& g = self.cast<const OccupancyGrid&>();
            return view_of(g.observed_data(), {g.height(), g.width()}, self);
          },
          "uint8 (height, width) read-only view: 1 where a cell was ever updated")
      .def("probabilities",
           [](const OccupancyGrid& g) {
             py::array_t<float> out({py::ssize_t(g.height()), py::ssize_t(g.width())});
             auto o = out.mutable_unchecked<2>();
             for (int j = 0; j < g.height(); ++j)
               for (int i = 0; i < g.width(); ++i) o(j, i) = g.occupancy(i, j);
             return out;
           },
           "float32 (height, width) P(occupied), NaN for cells never observed (a new array)")
      .def("states", &states_of, "uint8 (height, width) of CellState values (a new array)")
      .def("to_ros_values",
           [](const OccupancyGrid& g, bool percent) {
             return array_from_vector(g.to_ros_values(percent ? mp::RosValues::kPercent : mp::RosValues::kTrinary),
                                      {py::ssize_t(g.height()), py::ssize_t(g.width())});
           },
           py::arg("percent") = false,
           "nav_msgs/OccupancyGrid data as int8 (height, width): -1 / 0 / 100 by state, or round(100 p) with percent")
      .def("__repr__", [](const OccupancyGrid& g) {
        return "OccupancyGrid(width=" + std::to_string(g.width()) + ", height=" + std::to_string(g.height()) +
               ", resolution_m=" + py::repr(py::float_(g.resolution())).cast<std::string>() + ")";
      });
}

void bind_insertion(py::module_& m) {
  ParamsClass<mp::InsertionParams>(m, "InsertionParams", "How scans are turned into updates.")
      .field("no_return_clear_m", &mp::InsertionParams::no_return_clear_m,
             "[m] no-return beams clear free space up to min(this, range_max); 0 disables")
      .field("clear_from_m", &mp::InsertionParams::clear_from_m, "[m] cells nearer the sensor are never cleared")
      .finish();
  py::class_<mp::InsertionStats>(m, "InsertionStats", "What one insert_scan call did.")
      .def_readonly("beams_hit", &mp::InsertionStats::beams_hit)
      .def_readonly("beams_cleared", &mp::InsertionStats::beams_cleared)
      .def_readonly("beams_ignored", &mp::InsertionStats::beams_ignored)
      .def_readonly("beams_outside", &mp::InsertionStats::beams_outside)
      .def_readonly("cells_updated", &mp::InsertionStats::cells_updated);
  m.def("insert_scan",
        [](OccupancyGrid& grid, const travkit::LaserScan& scan, const travkit::Pose2& T_map_sensor,
           const mp::InsertionParams& params) {
          py::gil_scoped_release release;
          return mp::insert_scan(grid, scan, T_map_sensor, params);
        },
        py::arg("grid"), py::arg("scan"), py::arg("T_map_sensor"), py::arg("params") = mp::InsertionParams{},
        "Inserts one scan taken at T_map_sensor (Pose2 in the grid's world frame) with an exact grid traversal. "
        "Raises travkit.Error for bad params, a bad scan header or a non-finite pose. The GIL is released.");

  ParamsClass<mp::CloudBandParams>(m, "CloudBandParams", "Which cloud points are obstacles, in the map frame.")
      .field("z_min_m", &mp::CloudBandParams::z_min_m, "[m] ground clearance")
      .field("z_max_m", &mp::CloudBandParams::z_max_m, "[m] robot height h_r")
      .field("range_max_m", &mp::CloudBandParams::range_max_m, "[m] horizontal distance limit")
      .field("clear_free_space", &mp::CloudBandParams::clear_free_space, "trace free cells to every obstacle cell")
      .finish();
  py::class_<mp::CloudInsertionStats>(m, "CloudInsertionStats", "What one CloudBandInserter.insert call did.")
      .def_readonly("points_in_band", &mp::CloudInsertionStats::points_in_band)
      .def_readonly("points_ignored", &mp::CloudInsertionStats::points_ignored)
      .def_readonly("obstacle_cells", &mp::CloudInsertionStats::obstacle_cells)
      .def_readonly("free_cells", &mp::CloudInsertionStats::free_cells);
  py::class_<mp::CloudBandInserter>(m, "CloudBandInserter",
                                    "Inserts the obstacle band of 3D clouds at 6-DOF poses, one hit per cell per frame.")
      .def(py::init<const mp::CloudBandParams&>(), py::arg("params") = mp::CloudBandParams{})
      .def_property_readonly("params", &mp::CloudBandInserter::params)
      .def("insert",
           [](mp::CloudBandInserter& inserter, OccupancyGrid& grid, const py::handle& points,
              const Eigen::Matrix4d& T_map_sensor) {
             const CloudArg cloud = cloud_from_numpy(points, "CloudBandInserter.insert");
             const travkit::Pose3d pose = pose3_from_matrix(T_map_sensor, "CloudBandInserter.insert");
             py::gil_scoped_release release;
             return cloud.visit([&](const auto& view) { return inserter.insert(grid, view, pose); });
           },
           py::arg("grid"), py::arg("points"), py::arg("T_map_sensor"),
           "points: (N, >= 3) or structured x, y, z [m] in the sensor frame; T_map_sensor: 4 x 4. The GIL is released.");
}

void bind_files(py::module_& m) {
  py::enum_<mp::MapMode>(m, "MapMode", "How map_server turns a pixel's occupancy into a cell.")
      .value("TRINARY", mp::MapMode::kTrinary)
      .value("SCALE", mp::MapMode::kScale)
      .value("RAW", mp::MapMode::kRaw);
  py::class_<mp::MapMetadata>(m, "MapMetadata", "The YAML fields of a map_server map.")
      .def_readonly("image", &mp::MapMetadata::image)
      .def_readonly("resolution", &mp::MapMetadata::resolution, "[m]")
      .def_readonly("origin", &mp::MapMetadata::origin, "Pose2 of the lower-left pixel's lower-left corner")
      .def_readonly("negate", &mp::MapMetadata::negate)
      .def_readonly("occupied_thresh", &mp::MapMetadata::occupied_thresh)
      .def_readonly("free_thresh", &mp::MapMetadata::free_thresh)
      .def_readonly("mode", &mp::MapMetadata::mode);
  py::class_<mp::MapFile>(m, "MapFile", "A map_server map: its YAML fields and the grid.")
      .def_readonly("metadata", &mp::MapFile::metadata)
      .def_readonly("grid", &mp::MapFile::grid);
  m.def("read_map", &mp::read_map, py::arg("yaml_path"), py::arg("params") = mp::LogOddsParams{},
        "Reads a map_server YAML and its image. Raises travkit.Error naming a bad key, value or image.");
  m.def("write_map", &mp::write_map<OccupancyGrid>, py::arg("grid"), py::arg("yaml_path"),
        py::arg("mode") = mp::MapMode::kTrinary,
        "Writes yaml_path and, beside it, the .pgm: TRINARY as map_saver does (254 free, 0 occupied, 205 "
        "unknown), RAW each known cell's probability as a percent (255 unknown). Raises travkit.Error for SCALE.");
}

void bind_traversable(py::module_& m) {
  py::class_<mp::TraversableResult>(m, "TraversableResult", "What one traversable-area query found.")
      .def_readonly("area_m2", &mp::TraversableResult::area_m2, "[m^2]")
      .def_readonly("cells", &mp::TraversableResult::cells, "reachable free, unblocked cells")
      .def_readonly("robot_cell_free", &mp::TraversableResult::robot_cell_free)
      .def("__repr__", [](const mp::TraversableResult& r) {
        return "TraversableResult(area_m2=" + py::repr(py::float_(r.area_m2)).cast<std::string>() +
               ", cells=" + std::to_string(r.cells) + ", robot_cell_free=" + (r.robot_cell_free ? "True" : "False") + ")";
      });
  const char* doc =
      "Free area [m^2] reachable from robot_xy [m] (4-connected) after inflating obstacles by robot_radius_m [m]; "
      "unknown cells are not traversable. Raises travkit.Error for a bad radius or grid.";
  m.def("traversable_area",
        [](const OccupancyGrid& grid, const Eigen::Vector2d& robot_xy, double robot_radius_m) {
          py::gil_scoped_release release;
          return mp::traversable_area(grid, robot_xy, robot_radius_m);
        },
        py::arg("grid"), py::arg("robot_xy"), py::arg("robot_radius_m"), doc);
  m.def("traversable_area",
        [](const ArrayGrid& grid, const Eigen::Vector2d& robot_xy, double robot_radius_m) {
          py::gil_scoped_release release;
          return mp::traversable_area(grid, robot_xy, robot_radius_m);
        },
        py::arg("grid"), py::arg("robot_xy"), py::arg("robot_radius_m"), doc);
}

}  // namespace

void bind_mapping(py::module_& m) {
  bind_grid(m);
  bind_insertion(m);
  bind_files(m);
  bind_traversable(m);
}

}  // namespace travkit_python
