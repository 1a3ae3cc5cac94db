#include "travkit/pff/vertical_bands.hpp"

#include <limits>

#include <catch2/catch.hpp>

using travkit::pff::Band;

TEST_CASE("VerticalBands splits heights into the sections of Fig. 3a", "[pff][bands]") {
  const travkit::pff::VerticalBands bands{0.40f, 0.05f, 0.03f, 0.08f};
  CHECK(bands.classify(0.41f) == Band::kAboveRobot);
  CHECK(bands.classify(0.40f) == Band::kObstacle);  // h_r itself touches the robot
  CHECK(bands.classify(0.20f) == Band::kObstacle);
  CHECK(bands.classify(0.05f) == Band::kObstacle);
  CHECK(bands.classify(0.04f) == Band::kClearance);
  CHECK(bands.classify(0.03f) == Band::kFloor);
  CHECK(bands.classify(0.0f) == Band::kFloor);
  CHECK(bands.classify(-0.08f) == Band::kFloor);
  CHECK(bands.classify(-0.0801f) == Band::kHole);
  CHECK(bands.classify(-5.0f) == Band::kHole);
  CHECK(bands.classify(std::numeric_limits<float>::quiet_NaN()) == Band::kInvalid);
  CHECK(bands.classify(std::numeric_limits<float>::infinity()) == Band::kAboveRobot);
  CHECK(bands.classify(-std::numeric_limits<float>::infinity()) == Band::kHole);
}
