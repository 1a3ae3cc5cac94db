// One simulated VLP-16 frame (office scene) into a 5 cm OcTree: OctoMap's
// insertPointCloud of the full cloud (baseline) against travkit's reduced
// insertion, into an empty tree and into a tree that already holds the frame.
#include <benchmark/benchmark.h>

#include <octomap/OcTree.h>

#include "travkit/adapters/octomap.hpp"
#include "travkit/sim/paper000_scenes.hpp"
#include "travkit/sim/vlp16_sim.hpp"

namespace {

struct Frame {
  std::vector<travkit::sim::LidarPoint> points;
  travkit::Pose3d T_map_sensor;
  octomap::Pointcloud map_cloud;  // the same points in the map frame, for OctoMap
  octomap::point3d origin;
};

const Frame& frame() {
  static const Frame f = [] {
    const travkit::sim::SceneWithInfo office = travkit::sim::office_scene();
    travkit::sim::Vlp16Simulator lidar(travkit::sensors::Vlp16Geometry::default_geometry(),
                                       travkit::sensors::Vlp16Params{}, travkit::sim::RangeNoise::lidar_default(), 7);
    Frame out;
    out.T_map_sensor = travkit::make_pose<double>(office.robot_start.x, office.robot_start.y, 0.45, 0.02, -0.03, 0.3);
    lidar.simulate(office.scene, out.T_map_sensor, out.points);
    for (const auto& p : out.points) {
      const Eigen::Vector3d w = out.T_map_sensor * Eigen::Vector3d(double(p.x), double(p.y), double(p.z));
      out.map_cloud.push_back(static_cast<float>(w.x()), static_cast<float>(w.y()), static_cast<float>(w.z()));
    }
    const Eigen::Vector3d o = out.T_map_sensor.translation();
    out.origin = octomap::point3d(static_cast<float>(o.x()), static_cast<float>(o.y()), static_cast<float>(o.z()));
    return out;
  }();
  return f;
}

void BM_OctomapInsert_RawEmptyTree(benchmark::State& state) {
  const Frame& f = frame();
  for (auto _ : state) {
    octomap::OcTree tree(0.05);
    tree.insertPointCloud(f.map_cloud, f.origin);
    benchmark::DoNotOptimize(tree.size());
  }
  state.counters["points"] = double(f.points.size());
}
BENCHMARK(BM_OctomapInsert_RawEmptyTree)->Unit(benchmark::kMillisecond);

void BM_OctomapInsert_ReducedEmptyTree(benchmark::State& state) {
  const Frame& f = frame();
  travkit::adapters::OctomapInserter inserter;
  for (auto _ : state) {
    octomap::OcTree tree(0.05);
    const auto& stats = inserter.insert(tree, f.points, f.T_map_sensor);
    benchmark::DoNotOptimize(stats.rays);
  }
  state.counters["rays"] = double(inserter.stats().rays);
}
BENCHMARK(BM_OctomapInsert_ReducedEmptyTree)->Unit(benchmark::kMillisecond);

void BM_OctomapInsert_RawExistingTree(benchmark::State& state) {
  const Frame& f = frame();
  octomap::OcTree tree(0.05);
  tree.insertPointCloud(f.map_cloud, f.origin);
  for (auto _ : state) {
    tree.insertPointCloud(f.map_cloud, f.origin);
    benchmark::DoNotOptimize(tree.size());
  }
}
BENCHMARK(BM_OctomapInsert_RawExistingTree)->Unit(benchmark::kMillisecond);

void BM_OctomapInsert_ReducedExistingTree(benchmark::State& state) {
  const Frame& f = frame();
  octomap::OcTree tree(0.05);
  travkit::adapters::OctomapInserter inserter;
  inserter.insert(tree, f.points, f.T_map_sensor);
  for (auto _ : state) {
    const auto& stats = inserter.insert(tree, f.points, f.T_map_sensor);
    benchmark::DoNotOptimize(stats.rays);
  }
}
BENCHMARK(BM_OctomapInsert_ReducedExistingTree)->Unit(benchmark::kMillisecond);

}  // namespace
