#pragma once
// One hypothesis of the particle filter.
#include "travkit/core/pose.hpp"

namespace travkit::localization {

/// A pose hypothesis of the robot's base in the map frame and its
/// importance weight (the particle set's weights sum to 1 after each update).
struct Particle {
  Pose2 pose;
  double weight = 0.0;
};

}  // namespace travkit::localization
