#pragma once
// travkit's umbrella header: every block that needs no optional dependency.
// Adapters (travkit/adapters/pcl.hpp, octomap.hpp) are included on their own.
// The simulator is a component of its own (travkit::sim, travkit/sim/sim.hpp),
// and the papers' experiments live with the examples (examples/experiments/).
#include "travkit/version.hpp"
#include "travkit/core/core.hpp"
#include "travkit/exploration/exploration.hpp"
#include "travkit/floors/floors.hpp"
#include "travkit/io/io.hpp"
#include "travkit/localization/localization.hpp"
#include "travkit/mapping/mapping.hpp"
#include "travkit/pff/pff.hpp"
#include "travkit/sensors/sensors.hpp"
#include "travkit/viz/viz.hpp"
