// SPDX-License-Identifier: BSD-3-Clause
// The extension module travkit._travkit: travkit.Error, then one
// submodule per block, each bound in its own translation unit.
#include <string>

#include "common.hpp"
#include "travkit/version.hpp"

PYBIND11_MODULE(_travkit, m) {
  namespace tp = travkit_python;
  namespace py = pybind11;
  m.doc() = "travkit: 2.5D indoor mapping for low-cost robots (C++ library bindings).";
  m.attr("__version__") = std::to_string(travkit::kVersionMajor) + "." + std::to_string(travkit::kVersionMinor) + "." +
                          std::to_string(travkit::kVersionPatch);
  // Invalid parameters and malformed input: the library's message, as a
  // ValueError subclass so `except ValueError` also catches it.
  py::register_exception<travkit::Error>(m, "Error", PyExc_ValueError);

  tp::bind_core(m);
  py::module_ sensors = m.def_submodule("sensors", "Sensor geometry: spherical maths, VLP-16, pinhole cameras, stepper LiDAR.");
  tp::bind_sensors(sensors);
  py::module_ pff = m.def_submodule("pff", "Point-cloud Fast Filter: clouds and depth images to laser scans.");
  tp::bind_pff(pff);
  py::module_ mapping = m.def_submodule("mapping", "Occupancy grids, scan and cloud insertion, map files, traversable area.");
  tp::bind_mapping(mapping);
  py::module_ floors = m.def_submodule("floors", "Barometric floor estimation and elevator rides.");
  tp::bind_floors(floors);
  py::module_ exploration = m.def_submodule("exploration", "Frontier detection and goal choice.");
  tp::bind_exploration(exploration);
  py::module_ localization = m.def_submodule("localization", "AMCL and the EKF with the bundled models.");
  tp::bind_localization(localization);
  py::module_ io = m.def_submodule("io", "PCD and PGM files.");
  tp::bind_io(io);
  py::module_ sim = m.def_submodule("sim", "The simulator: scenes with ground truth and simulated sensors.");
  tp::bind_sim(sim);
}
