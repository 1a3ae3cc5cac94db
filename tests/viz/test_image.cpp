#include "travkit/viz/image.hpp"

#include <catch2/catch.hpp>

using travkit::viz::RgbImage;
namespace colors = travkit::viz::colors;

TEST_CASE("RgbImage sets, reads and clips pixels", "[viz]") {
  RgbImage image(4, 3, colors::kWhite);
  REQUIRE(image.bytes().size() == 36);
  image.set(3, 2, colors::kRed);
  CHECK(image.at(3, 2) == colors::kRed);
  CHECK(image.bytes()[(2 * 4 + 3) * 3] == colors::kRed.r);
  image.set(4, 0, colors::kBlack);
  image.set(-1, 1, colors::kBlack);
  CHECK(image.at(0, 1) == colors::kWhite);
  CHECK(image.at(9, 9) == colors::kBlack);
  CHECK(RgbImage(-3, 5).bytes().empty());
}

TEST_CASE("RgbImage draws lines end point to end point, clipped", "[viz]") {
  RgbImage image(10, 10, colors::kWhite);
  image.line(0, 0, 9, 9, colors::kBlue);
  for (int i = 0; i < 10; ++i) REQUIRE(image.at(i, i) == colors::kBlue);
  CHECK(image.at(1, 0) == colors::kWhite);
  image.line(-1000000, 5, 1000000, 5, colors::kRed);  // bounded walk, clipped
  CHECK(image.at(0, 5) == colors::kRed);
  CHECK(image.at(9, 5) == colors::kRed);
  image.dot(5, 2, 1, colors::kGreen);
  CHECK(image.at(4, 1) == colors::kGreen);
  CHECK(image.at(6, 3) == colors::kGreen);
  CHECK(image.at(7, 2) == colors::kWhite);
}
