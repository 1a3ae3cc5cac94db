// SPDX-License-Identifier: BSD-3-Clause
// travkit.exploration: paper 003's frontier detection and goal choice on
// an OccupancyGrid, an ArrayGrid or a plain numpy occupancy array.
#include <optional>
#include <string>
#include <vector>

#include "common.hpp"
#include "travkit/exploration/classify.hpp"
#include "travkit/exploration/frontier_detector.hpp"
#include "travkit/exploration/goal_selection.hpp"
#include "travkit/mapping/occupancy_grid.hpp"

namespace travkit_python {

namespace {

namespace ex = travkit::exploration;

py::tuple cell_tuple(const Eigen::Vector2i& c) { return py::make_tuple(c.x(), c.y()); }

void bind_classification(py::module_& m) {
  py::enum_<ex::CellClass>(m, "CellClass", "A cell as exploration sees it.")
      .value("UNKNOWN", ex::CellClass::kUnknown)
      .value("OPEN", ex::CellClass::kOpen)
      .value("OCCUPIED", ex::CellClass::kOccupied);
  ParamsClass<ex::ClassificationParams>(m, "ClassificationParams", "Thresholds on P(occupied).")
      .field("free_threshold", &ex::ClassificationParams::free_threshold, "open below this probability, in [0, 0.5]")
      .field("occupied_threshold", &ex::ClassificationParams::occupied_threshold,
             "occupied above this probability, in [0.5, 1]")
      .finish();

  py::class_<ex::ClassifiedGrid>(m, "ClassifiedGrid", "One CellClass per cell, with the grid's geometry.")
      .def_property_readonly("width", &ex::ClassifiedGrid::width, "[cells]")
      .def_property_readonly("height", &ex::ClassifiedGrid::height, "[cells]")
      .def_property_readonly("resolution", &ex::ClassifiedGrid::resolution, "[m]")
      .def_property_readonly("origin", &ex::ClassifiedGrid::origin)
      .def_property_readonly(
          "cells",
          [](const py::object& self) {
            const auto& g = self.cast<const ex::ClassifiedGrid&>();
            return view_of(reinterpret_cast<const std::uint8_t*>(g.data()), {g.height(), g.width()}, self);
          },
          "uint8 (height, width) read-only view of CellClass values (0 unknown, 1 open, 16 occupied)")
      .def("count", &ex::ClassifiedGrid::count, py::arg("cell_class"))
      .def("world_to_cell",
           [](const ex::ClassifiedGrid& g, double x, double y) -> std::optional<py::tuple> {
             const auto c = g.world_to_cell(x, y);
             if (!c) return std::nullopt;
             return cell_tuple(*c);
           },
           py::arg("x"), py::arg("y"), "(i, j) of the cell holding (x, y) [m], or None")
      .def("cell_center", &ex::ClassifiedGrid::cell_center, py::arg("i"), py::arg("j"), "[m]");

  const char* doc = "Classifies every cell by the thresholds (the grid's own for an OccupancyGrid when params is "
                    "None) into a ClassifiedGrid.";
  m.def("classify",
        [](const travkit::mapping::OccupancyGrid& grid, const std::optional<ex::ClassificationParams>& params) {
          ex::ClassifiedGrid out;
          py::gil_scoped_release release;
          if (params) {
            ex::classify(grid, *params, out);
          } else {
            ex::classify(grid, out);
          }
          return out;
        },
        py::arg("grid"), py::arg("params") = py::none(), doc);
  m.def("classify",
        [](const ArrayGrid& grid, const std::optional<ex::ClassificationParams>& params) {
          ex::ClassifiedGrid out;
          py::gil_scoped_release release;
          ex::classify(grid, params.value_or(ex::ClassificationParams{}), out);
          return out;
        },
        py::arg("grid"), py::arg("params") = py::none(), doc);
  m.def("classify",
        [](const py::array& occupancy, double resolution_m, const travkit::Pose2& origin,
           const std::optional<ex::ClassificationParams>& params) {
          const ArrayGrid grid = array_grid(occupancy, resolution_m, origin, "classify");
          ex::ClassifiedGrid out;
          py::gil_scoped_release release;
          ex::classify(grid, params.value_or(ex::ClassificationParams{}), out);
          return out;
        },
        py::arg("occupancy"), py::arg("resolution_m"), py::arg("origin") = travkit::Pose2{},
        py::arg("params") = py::none(),
        "Classifies a float (height, width) array of P(occupied) (NaN unknown; row j along +y), resolution_m [m].");
}

void bind_frontiers(py::module_& m) {
  ParamsClass<ex::RegionSizeParams>(m, "RegionSizeParams", "Frontier regions below these limits are dropped.")
      .field("min_region_cells", &ex::RegionSizeParams::min_region_cells, "[cells] smaller regions are noise, >= 1")
      .field("min_region_length_m", &ex::RegionSizeParams::min_region_length_m,
             "[m] cells * resolution must reach this, finite and >= 0")
      .finish();
  ParamsClass<ex::FrontierParams>(m, "FrontierParams", "Frontier detection.")
      .field("median_size", &ex::FrontierParams::median_size, "[cells] median window side, odd in [1, 15]; 1 = off")
      .field("region_size", &ex::FrontierParams::region_size, "RegionSizeParams")
      .finish();

  using R = ex::FrontierRegion;
  py::class_<R>(m, "FrontierRegion", "One connected frontier region.")
      .def_readonly("first", &R::first, "position of its first cell in FrontierSet.cells")
      .def_readonly("cell_count", &R::cell_count, "[cells]")
      .def_readonly("length_m", &R::length_m, "[m] cell_count * resolution")
      .def_readonly("centroid_m", &R::centroid_m, "[m] world mean of the cell centres")
      .def_property_readonly("goal_cell", [](const R& r) { return cell_tuple(r.goal_cell); },
                             "(i, j) of the open cell nearest the centroid")
      .def_readonly("goal_m", &R::goal_m, "[m] world centre of goal_cell");

  using S = ex::FrontierSet;
  py::class_<S>(m, "FrontierSet", "The frontiers of one map, regions ordered by their smallest cell index.")
      .def_property_readonly(
          "cells",
          [](const py::object& self) {
            const auto& s = self.cast<const S&>();
            return view_of(s.cells.data(), {py::ssize_t(s.cells.size())}, self);
          },
          "uint32 row-major cell indices (j * width + i), grouped by region")
      .def_readonly("regions", &S::regions, "list of FrontierRegion")
      .def_readonly("frontier_cells", &S::frontier_cells)
      .def_readonly("dropped_regions", &S::dropped_regions)
      .def_readonly("outside_area_cells", &S::outside_area_cells)
      .def("cells_of",
           [](const py::object& self, const R& region) {
             const auto& s = self.cast<const S&>();
             if (region.first + region.cell_count > s.cells.size()) {
               throw py::index_error("FrontierSet.cells_of: the region is not one of this set's");
             }
             return view_of(s.cells.data() + region.first, {py::ssize_t(region.cell_count)}, self);
           },
           py::arg("region"), "uint32 row-major indices of one region's cells")
      .def("__len__", [](const S& s) { return s.regions.size(); });

  py::class_<ex::FrontierDetector>(m, "FrontierDetector",
                                   "Median filter, frontier cells and regions; keeps its buffers between calls.")
      .def(py::init<const ex::FrontierParams&>(), py::arg("params") = ex::FrontierParams{})
      .def("detect",
           [](ex::FrontierDetector& d, const ex::ClassifiedGrid& cells) {
             py::gil_scoped_release release;
             return d.detect(cells);
           },
           py::arg("cells"), "The frontiers of a ClassifiedGrid (a copy).")
      .def_property_readonly("filtered", &ex::FrontierDetector::filtered, "the median-filtered ClassifiedGrid")
      .def_property_readonly("params", &ex::FrontierDetector::params);
}

void bind_goals(py::module_& m) {
  py::enum_<ex::GoalStatus>(m, "GoalStatus", "Why a goal was or was not chosen.")
      .value("CHOSEN", ex::GoalStatus::kChosen)
      .value("NO_FRONTIER", ex::GoalStatus::kNoFrontier)
      .value("NONE_REACHABLE", ex::GoalStatus::kNoneReachable)
      .value("ROBOT_OUTSIDE", ex::GoalStatus::kRobotOutside)
      .value("ROBOT_NOT_FREE", ex::GoalStatus::kRobotNotFree);
  py::class_<ex::Blacklist>(m, "Blacklist", "Failed goals and the radius around each that is excluded.")
      .def(py::init([](const std::vector<Eigen::Vector2d>& goals_m, double radius_m) {
             return ex::Blacklist{goals_m, radius_m};
           }),
           py::arg("goals_m") = std::vector<Eigen::Vector2d>{}, py::arg("radius_m") = 0.5,
           "goals_m: world positions [m]; radius_m: [m] exclusion radius, finite and >= 0")
      .def_readwrite("goals_m", &ex::Blacklist::goals_m, "[m] list of (x, y)")
      .def_readwrite("radius_m", &ex::Blacklist::radius_m, "[m]")
      .def("add", &ex::Blacklist::add, py::arg("goal_m"));
  using G = ex::Goal;
  py::class_<G>(m, "Goal", "The chosen frontier goal.")
      .def_readonly("region", &G::region, "index into FrontierSet.regions")
      .def_property_readonly("cell", [](const G& g) { return cell_tuple(g.cell); }, "(i, j)")
      .def_readonly("position_m", &G::position_m, "[m] world centre of the cell")
      .def_readonly("path_distance_m", &G::path_distance_m, "[m] shortest drive from the robot's cell")
      .def_readonly("straight_distance_m", &G::straight_distance_m, "[m]")
      .def_readonly("region_cells", &G::region_cells, "[cells]")
      .def_readonly("region_length_m", &G::region_length_m, "[m]");
  using C = ex::GoalChoice;
  py::class_<C>(m, "GoalChoice", "The answer of GoalSelector.choose.")
      .def_readonly("status", &C::status)
      .def_readonly("goal", &C::goal, "Goal, or None")
      .def_readonly("regions", &C::regions)
      .def_readonly("unreachable", &C::unreachable)
      .def_readonly("blacklisted", &C::blacklisted)
      .def_readonly("explanation", &C::explanation, "one line for logs and people")
      .def("done", &C::done, "True when nothing reachable is left to explore")
      .def("__repr__", [](const C& c) { return "GoalChoice(" + c.explanation + ")"; });
  py::class_<ex::GoalSelector>(m, "GoalSelector", "Chooses the frontier nearest by path, obstacles inflated.")
      .def(py::init<>())
      .def("choose",
           [](ex::GoalSelector& s, const ex::ClassifiedGrid& map, const ex::FrontierSet& frontiers,
              const Eigen::Vector2d& robot_m, double robot_radius_m, const ex::Blacklist& blacklist) {
             py::gil_scoped_release release;
             return s.choose(map, frontiers, robot_m, robot_radius_m, blacklist);
           },
           py::arg("cells"), py::arg("frontiers"), py::arg("robot_xy"), py::arg("robot_radius_m"),
           py::arg("blacklist") = ex::Blacklist{},
           "robot_xy [m] in the map's world frame, robot_radius_m [m]. Raises travkit.Error for a bad radius.");
}

}  // namespace

void bind_exploration(py::module_& m) {
  bind_classification(m);
  bind_frontiers(m);
  bind_goals(m);
}

}  // namespace travkit_python
