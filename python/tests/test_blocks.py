# SPDX-License-Identifier: BSD-3-Clause
"""The other blocks from Python: floors and frontiers against the C++
reference on bundled real data, maps, files, sensors, localization and the
simulator against known values, round trips and closed forms."""
import numpy as np
import pytest

import travkit
from conftest import hex_floats


def test_floors_match_cpp_sample_by_sample_and_from_arrays(reference, data_dir):
    path = data_dir / "baro" / "pa" / "falcon_mudd_a_4_11.csv"
    lines = reference("floors", path)
    expected = [(*hex_floats(l[1:3]), int(l[3]), int(l[4]), *hex_floats(l[5:6]), int(l[6]), bool(int(l[7])))
                for l in lines if l[0] == "transition"]
    accepted = int(lines[-1][1])
    assert len(expected) >= 1
    t, p = np.loadtxt(path, delimiter=",", skiprows=1, unpack=True)

    def as_tuples(changes):
        return [(c.t_start_s, c.t_end_s, c.from_floor, c.to_floor, c.height_change_m, int(c.kind), c.tentative)
                for c in changes]

    one_by_one = travkit.floors.BarometricFloorEstimator()
    changes = [e.transition for e in (one_by_one.update(ti, pi) for ti, pi in zip(t, p)) if e.transition]
    last = one_by_one.finish()
    assert as_tuples(changes + ([last] if last else [])) == expected
    assert one_by_one.stats.accepted == accepted
    for c in changes:  # the lag-corrected instants bracket the rules' own
        assert c.t_departure_s is not None and c.t_arrival_s is not None
        assert c.t_departure_s <= c.t_start_s <= c.t_arrival_s <= c.t_end_s

    whole = travkit.floors.BarometricFloorEstimator()
    out = whole.update_many(t, p)
    last = whole.finish()
    assert as_tuples(out["transitions"] + ([last] if last else [])) == expected
    assert out["floor"].shape == t.shape and out["floor"].dtype == np.int32
    assert out["transitions"][0].kind == travkit.floors.TransitionKind.ELEVATOR
    with pytest.raises(TypeError, match="one length"):
        whole.update_many(t, p[:-1])


def test_floor_params_and_elevator_detector():
    with pytest.raises(travkit.Error, match="low_pass_cutoff_hz"):
        travkit.floors.FloorEstimatorParams(low_pass_cutoff_hz=0.0)
    assert "window_s=10.0" in repr(travkit.floors.FloorEstimatorParams())
    # a synthetic ride: rest, +0.5 m/s^2 for 2 s, cruise 8 s, -0.5 m/s^2 for 2 s, rest; a little
    # seeded sensor noise, since a reading that never changes is a stuck sensor
    rate = 100.0
    t = np.arange(0.0, 40.0, 1.0 / rate)
    a = 9.81 + np.random.default_rng(5).normal(0.0, 0.01, t.shape)
    a[(t >= 10) & (t < 12)] += 0.5
    a[(t >= 20) & (t < 22)] -= 0.5
    rides = travkit.floors.ElevatorDetector().update_many(t, a)
    assert len(rides) == 1
    assert rides[0].height_m == pytest.approx(1.0 * 10.0, rel=0.15)  # v = 1 m/s for ~10 s
    assert travkit.floors.height_difference_m(101325.0, travkit.floors.pressure_at_height_pa(101325.0, 3.0)) == \
        pytest.approx(3.0)


def test_frontiers_and_goal_match_cpp(reference, data_dir):
    yaml = data_dir / "willow-2010-02-18-0.10.yaml"
    lines = reference("frontiers", yaml, 9.0, 30.0)
    frontier_cells, regions = int(lines[0][1]), int(lines[0][3])
    goal = (int(lines[1][1]), int(lines[1][2]), float.fromhex(lines[1][3]))
    ex = travkit.exploration
    grid = travkit.mapping.read_map(str(yaml)).grid
    cells = ex.classify(grid)
    frontiers = ex.FrontierDetector().detect(cells)
    assert (frontiers.frontier_cells, len(frontiers.regions)) == (frontier_cells, regions)
    choice = ex.GoalSelector().choose(cells, frontiers, (9.0, 30.0), 0.2)
    assert choice.status == ex.GoalStatus.CHOSEN
    assert (*choice.goal.cell, choice.goal.path_distance_m) == goal
    # the same on the grid's probabilities as a plain numpy array
    from_array = ex.classify(grid.probabilities(), resolution_m=grid.resolution, origin=grid.origin)
    assert np.array_equal(from_array.cells, cells.cells)
    region = frontiers.regions[0]
    assert len(frontiers.cells_of(region)) == region.cell_count
    assert ex.GoalSelector().choose(cells, frontiers, (-100.0, 0.0), 0.2).status == ex.GoalStatus.ROBOT_OUTSIDE
    with pytest.raises(travkit.Error, match="radius"):
        ex.GoalSelector().choose(cells, frontiers, (9.0, 30.0), 0.2, ex.Blacklist(radius_m=-1.0))


def test_grid_views_scan_insertion_and_map_files(tmp_path):
    mp = travkit.mapping
    grid = mp.OccupancyGrid(100, 80, 0.05, travkit.Pose2(-2.5, -2.0, 0.0))
    scan = travkit.LaserScan()
    scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max = -0.5, 0.01, 0.1, 10.0
    scan.ranges = np.full(101, 2.0, np.float32)
    stats = mp.insert_scan(grid, scan, travkit.Pose2(0.0, 0.0, 0.0))
    assert stats.beams_hit == 101 and stats.cells_updated > 0
    view = grid.log_odds
    assert view.shape == (80, 100) and not view.flags.writeable
    states = grid.states()
    i, j = grid.world_to_cell(2.0 + 0.01, 0.0)
    assert states[j, i] == int(mp.CellState.OCCUPIED)
    assert grid.observed.sum() == np.count_nonzero(~np.isnan(grid.probabilities()))
    assert np.array_equal(grid.to_ros_values() == 100, states == int(mp.CellState.OCCUPIED))
    grid.update_hit(0, 0)
    assert grid.log_odds[0, 0] > 0.0  # the view follows the grid
    with pytest.raises(travkit.Error, match="T_map_sensor|finite"):
        mp.insert_scan(grid, scan, travkit.Pose2(np.nan, 0.0, 0.0))

    path = tmp_path / "map.yaml"
    mp.write_map(grid, str(path))
    back = mp.read_map(str(path))
    assert np.array_equal(back.grid.states(), grid.states())
    assert back.metadata.resolution == pytest.approx(0.05)
    raw_path = tmp_path / "raw.yaml"
    mp.write_map(grid, str(raw_path), mp.MapMode.RAW)
    raw = mp.read_map(str(raw_path))
    assert raw.metadata.mode == mp.MapMode.RAW
    assert np.array_equal(raw.grid.observed, grid.observed)
    known = grid.observed.astype(bool)
    assert np.max(np.abs(raw.grid.probabilities()[known] - grid.probabilities()[known])) <= 0.005 + 1e-6
    with pytest.raises(travkit.Error, match="kRaw"):
        mp.write_map(grid, str(raw_path), mp.MapMode.SCALE)
    with pytest.raises(travkit.Error, match="cannot open"):
        mp.read_map(str(tmp_path / "missing.yaml"))

    # the traversable area on the grid and on its probabilities as an ArrayGrid
    on_grid = mp.traversable_area(grid, (0.5, 0.0), 0.1)
    array = mp.ArrayGrid(grid.probabilities(), 0.05, grid.origin)
    assert on_grid.area_m2 > 0.5
    on_array = mp.traversable_area(array, (0.5, 0.0), 0.1)
    assert (on_array.cells, on_array.robot_cell_free) == (on_grid.cells, True)
    with pytest.raises(travkit.Error, match="robot_radius_m"):
        mp.traversable_area(grid, (0.5, 0.0), -1.0)


def test_cloud_insertion_reads_any_layout():
    mp = travkit.mapping
    points = np.array([[1.0, 0.0, 0.2], [1.0, 0.5, 0.2], [1.0, 0.5, 2.0]])
    for cloud in (points, points.astype(np.float32), np.asfortranarray(points)):
        grid = mp.OccupancyGrid(60, 60, 0.05, travkit.Pose2(-1.5, -1.5, 0.0))
        stats = mp.CloudBandInserter().insert(grid, cloud, travkit.make_pose(0, 0, 0))
        assert (stats.points_in_band, stats.points_ignored, stats.obstacle_cells) == (2, 1, 2)


def test_pcd_and_pgm_round_trips(tmp_path, data_dir):
    cloud = travkit.io.read_pcd(str(data_dir / "kinect_grabber_frame.pcd"))
    assert cloud.shape == (480, 640) and {"x", "y", "z"} <= set(cloud.dtype.names)
    travkit.io.write_pcd(str(tmp_path / "copy.pcd"), cloud)
    again = travkit.io.read_pcd(str(tmp_path / "copy.pcd"))
    assert again.shape == (480 * 640,)
    assert np.array_equal(again["x"], cloud["x"].ravel(), equal_nan=True)
    xyz = np.array([[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]])
    travkit.io.write_pcd(str(tmp_path / "xyz.pcd"), xyz)
    assert travkit.io.read_pcd(str(tmp_path / "xyz.pcd"))["z"].tolist() == [3.0, 6.0]
    (tmp_path / "bad.pcd").write_text("VERSION .7\nFIELDS x y\n")
    with pytest.raises(travkit.Error):
        travkit.io.read_pcd(str(tmp_path / "bad.pcd"))

    image = np.arange(12, dtype=np.uint16).reshape(3, 4) * 1000
    travkit.io.write_pgm(str(tmp_path / "a.pgm"), image, maxval=65535)
    back = travkit.io.read_pgm(str(tmp_path / "a.pgm"))
    assert back.maxval == 65535 and np.array_equal(back.pixels, image)
    with pytest.raises(travkit.Error, match="maxval|exceeds"):
        travkit.io.write_pgm(str(tmp_path / "b.pgm"), image, maxval=255)


def test_sensors(data_dir):
    s = travkit.sensors
    xyz = np.array([[1.0, 2.0, 3.0], [0.0, 0.0, -1.0], [-1.0, 0.5, 0.0]])
    assert np.allclose(s.to_cartesian_polar(s.from_cartesian_polar(xyz)), xyz)
    assert np.allclose(s.to_cartesian_elevation(s.from_cartesian_elevation(xyz)), xyz)
    assert np.allclose(s.to_cartesian_polar([[2.0, np.pi / 2, np.pi / 2]]), [[0.0, 2.0, 0.0]])
    with pytest.raises(TypeError, match=r"\(N, 3\)"):
        s.to_cartesian_polar(np.zeros((3, 2)))
    plan = s.plan_scan(s.StepperLidarParams())
    assert plan.readings == 320_000 and plan.scan_time_s == pytest.approx(1020.0, rel=1e-6)  # paper 004: 17 min
    with pytest.raises(travkit.Error, match="microstepping = 3"):
        s.StepperLidarParams(microstepping=3)
    geometry = s.Vlp16Geometry.from_calibration_yaml((data_dir / "vlp16_calibration.yaml").read_text())
    elevations = [geometry.elevation_rad(geometry.laser_of_ring(r)) for r in range(16)]
    assert elevations == sorted(elevations) and np.rad2deg(elevations[0]) == pytest.approx(-15.0, abs=0.5)
    with pytest.raises(IndexError):
        geometry.elevation_rad(16)
    with pytest.raises(travkit.Error, match="lasers"):
        s.Vlp16Geometry.from_calibration_yaml("num_lasers: 16\n")
    k = s.kinect_preset()
    assert (k.fx, k.cx, k.width) == (525.0, 320.0, 640)
    with pytest.raises(travkit.Error, match="fx = -1"):
        s.PinholeIntrinsics(fx=-1.0)
    depth = np.zeros((480, 640), np.uint16)
    depth[240, 320] = 2000
    cloud = s.back_project(k, depth)
    assert cloud.shape == (480, 640, 3) and np.allclose(cloud[240, 320], [0.0, 0.0, 2.0])
    assert np.isnan(cloud[0, 0]).all()


def test_simulated_vlp16_through_pff():
    scene = travkit.sim.fig6_static_scene()
    sim = travkit.sim.Vlp16Simulator(seed=3)
    T_world_sensor = travkit.make_pose(scene.robot_start.x, scene.robot_start.y, 0.4, yaw=scene.robot_start.yaw)
    cloud = sim.simulate(scene.scene, T_world_sensor)
    assert cloud.dtype.names == ("x", "y", "z", "intensity", "ring", "azimuth_rad") and len(cloud) > 10_000
    again = travkit.sim.Vlp16Simulator(seed=3).simulate(scene.scene, T_world_sensor)
    assert np.array_equal(cloud, again)  # seeded
    scan = travkit.pff.Filter(travkit.pff.PffParams.with_sensor_height(0.4)).process(cloud)
    assert scan.hits().sum() > 600
    camera = travkit.sim.DepthCameraSimulator(travkit.sensors.kinect_preset(), travkit.sim.RangeNoise(enabled=False))
    T = travkit.sim.world_optical_from_body(T_world_sensor)
    depth = camera.render(scene.scene, T)
    assert depth.shape == (480, 640) and np.isfinite(depth).mean() > 0.5
    assert camera.render_mm(scene.scene, T).dtype == np.uint16


def test_amcl_and_ekf(data_dir):
    lo = travkit.localization
    grid = travkit.mapping.read_map(str(data_dir / "willow-2010-02-18-0.10.yaml")).grid
    params = lo.AmclParams(min_particles=100, max_particles=500)
    params.likelihood.max_range_m = 20.0
    assert params.likelihood.max_range_m == 20.0  # nested parameters are edited in place
    amcl = lo.Amcl(grid, params, seed=1)
    assert amcl.last_status == lo.AmclStatus.NOT_INITIALIZED
    amcl.initialize(travkit.Pose2(9.0, 30.0, 0.0), np.diag([0.1, 0.1, 0.05]))
    particles = amcl.particles()
    assert particles.shape == (500, 4) and particles[:, 3].sum() == pytest.approx(1.0)
    assert np.allclose(particles[:, :2].mean(axis=0), [9.0, 30.0], atol=0.1)
    with pytest.raises(travkit.Error, match="max_particles"):
        lo.AmclParams(min_particles=10, max_particles=5)

    ekf = lo.PlanarEkf(np.zeros(3), np.eye(3) * 0.01)
    model = lo.UnicycleModel(speed_sigma=0.0, yaw_rate_sigma=0.0)
    assert ekf.predict(model, 2.0, np.array([0.5, 0.0])) == lo.EkfStatus.OK
    assert np.allclose(ekf.state, [1.0, 0.0, 0.0])
    result = ekf.update_range_bearing(np.array([3.0, 0.0]), np.array([2.0, 0.0]), np.eye(2) * 1e-4)
    assert result.accepted() and result.mahalanobis_squared == pytest.approx(0.0, abs=1e-12)
    assert ekf.predict(model, -1.0, np.zeros(2)) == lo.EkfStatus.REJECTED_TIME_STEP
    with pytest.raises(travkit.Error, match="positive definite"):
        lo.PlanarEkf(np.zeros(3), -np.eye(3))
