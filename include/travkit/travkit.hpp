#pragma once
// travkit's umbrella header: every block that needs no optional dependency.
// Adapters (travkit/adapters/pcl.hpp, octomap.hpp) are included on their own,
// and so are the papers' experiments (travkit/experiments/).
#include "travkit/version.hpp"
#include "travkit/core/core.hpp"
#include "travkit/exploration/exploration.hpp"
#include "travkit/floors/floors.hpp"
#include "travkit/io/io.hpp"
#include "travkit/localization/localization.hpp"
#include "travkit/mapping/mapping.hpp"
#include "travkit/pff/pff.hpp"
#include "travkit/sensors/sensors.hpp"
#include "travkit/sim/sim.hpp"
#include "travkit/viz/viz.hpp"
