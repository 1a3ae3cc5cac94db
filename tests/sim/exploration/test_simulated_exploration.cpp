#include "travkit/sim/exploration/simulated_exploration.hpp"

#include <catch2/catch.hpp>

#include <cstdio>

#include "travkit/sim/exploration/exploration_scoring.hpp"
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/sales_floor_scene.hpp"

namespace ex = travkit::exploration;

namespace {

struct Run {
  ex::SimExplorationResult result;
  ex::Coverage coverage;
};

Run explore(const travkit::sim::SceneWithInfo& info, const ex::ValidArea& area, std::uint64_t seed,
            std::size_t* goals_outside = nullptr) {
  const ex::SimExplorationParams params;
  std::size_t outside = 0;
  ex::SimExplorationResult result =
      ex::explore_scene(info.scene, info.area, info.robot_start, area, params, seed,
                        [&](const ex::ExplorationSnapshot& s) {
                          if (s.choice.goal && !area.contains(s.choice.goal->position_m)) ++outside;
                        });
  if (goals_outside) *goals_outside = outside;
  const ex::ClassifiedGrid truth = ex::ground_truth_map(info.scene, result.classified, area,
                                                        double(params.lidar.mount_height_m), double(params.lidar.mount_height_m));
  const ex::Coverage cov =
      ex::coverage(result.classified, truth, {info.robot_start.x, info.robot_start.y}, params.robot_radius_m);
  return {std::move(result), cov};
}

}  // namespace

TEST_CASE("auto-mapping the sales floor covers it and ends by itself", "[exploration][auto_mapping]") {
  const travkit::sim::SceneWithInfo info = travkit::sim::sales_floor_scene();
  const ex::ValidArea area = ex::ValidArea::rectangle(info.area.x_min, info.area.x_max, info.area.y_min,
                                                      info.area.y_max);
  std::size_t goals_outside = 99;
  const Run run = explore(info, area, 1, &goals_outside);
  const ex::SimExplorationResult& r = run.result;
  INFO("end: " << ex::to_string(r.end) << ", goals " << r.goals_m.size() << ", path " << r.path_m << " m");
  CHECK(r.ended_by_itself());
  CHECK(r.goals_m.size() < std::size_t(ex::SimExplorationParams{}.max_goals));
  CHECK(goals_outside == 0);
  for (const Eigen::Vector2d& g : r.goals_m) CHECK(area.contains(g));
  CHECK(run.coverage.fraction() >= 0.95);
  CHECK(run.coverage.reachable_m2 > 150.0);  // most of the 204 m^2 floor
  CHECK(r.path_m > 5.0);
  // Paper 003 Table 1: obstacle position errors. The paper's SLAM maps were
  // 0.09-0.43 m off; with the true pose ours are cell quantisation.
  for (const char* name : {"lingerie_table", "rack_1", "rack_2", "island_rack"}) {
    const auto e = ex::obstacle_error(info.scene, r.classified, name);
    INFO(name);
    REQUIRE(e);
    std::printf("sales floor obstacle %-14s error %.3f m (%zu cells)\n", name, e->error_m, e->cells);
    CHECK(e->error_m < 0.15);
  }
  std::printf("sales floor: coverage=%.4f path_m=%.2f goals=%zu time_s=%.1f scans=%zu end=%s\n",
              run.coverage.fraction(), r.path_m, r.goals_m.size(), r.time_s, r.scans, ex::to_string(r.end));
}

TEST_CASE("auto-mapping the office in a concave polygon stays inside it", "[exploration][auto_mapping]") {
  const travkit::sim::SceneWithInfo info = travkit::sim::office_scene();
  // An L over the office, clockwise: the upper-left part (x < 4.5, y > 4.5) is excluded.
  const ex::ValidArea area({{0.0, 0.0}, {0.0, 4.5}, {4.5, 4.5}, {4.5, 8.0}, {9.0, 8.0}, {9.0, 0.0}});
  std::size_t goals_outside = 99;
  const Run run = explore(info, area, 4, &goals_outside);
  CHECK(run.result.ended_by_itself());
  CHECK(goals_outside == 0);
  CHECK(run.coverage.fraction() >= 0.95);
}

TEST_CASE("a start outside the map or params out of range end clearly", "[exploration][auto_mapping]") {
  const travkit::sim::SceneWithInfo info = travkit::sim::office_scene();
  const ex::ValidArea area = ex::ValidArea::rectangle(0.0, 9.0, 0.0, 8.0);
  const auto far = ex::explore_scene(info.scene, info.area, travkit::Pose2{50.0, 50.0, 0.0}, area, {}, 1);
  CHECK(far.end == ex::ExplorationEnd::kRobotStuck);
  CHECK(far.goals_m.empty());
  ex::SimExplorationParams bad;
  bad.speed_mps = 0.0;
  CHECK_THROWS_WITH(ex::explore_scene(info.scene, info.area, info.robot_start, area, bad, 1),
                    Catch::Contains("speed_mps"));
}
