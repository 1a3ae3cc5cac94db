# SPDX-License-Identifier: BSD-3-Clause
"""travkit.pff against the C++ filter on the bundled VLP-16 and Kinect data:
the same ranges bit for bit for every numpy layout, errors with the
library's messages, the GIL released while a frame is filtered."""
import threading

import numpy as np
import pytest

import travkit
from conftest import hex_floats

pff = travkit.pff


def reference_scan(lines):
    """(ranges float32, stats list) from the reference's print_scan + print_stats."""
    beams = int(lines[0][1])
    ranges = np.array(hex_floats([l[0] for l in lines[3:3 + beams]]), dtype=np.float32)
    stats = [int(v) for v in lines[3 + beams][1:]]
    return ranges, stats


def stats_list(s):
    return [s.input_points, s.dropped_invalid, s.dropped_range, s.dropped_height, s.dropped_fov, s.floor_points,
            s.obstacle_points, s.hole_points, s.hole_bins, s.wall_bins, s.filled_bins]


@pytest.fixture(scope="module")
def vlp16(data_dir):
    return travkit.io.read_pcd(str(data_dir / "vlp16_indoor_room.pcd"))


@pytest.fixture(scope="module")
def vlp16_reference(reference, data_dir):
    return reference_scan(reference("pff", data_dir / "vlp16_indoor_room.pcd", 0.046, 0.40))


def xyz_of(cloud):
    return np.stack([cloud["x"], cloud["y"], cloud["z"]], axis=1)


def vlp16_filter():
    return pff.Filter(pff.PffParams.with_sensor_height(0.046))


def layouts(cloud):
    xyz = xyz_of(cloud).astype(np.float32)
    wide = np.zeros((len(xyz), 5), np.float32)
    wide[:, :3] = xyz
    every_other = np.zeros((len(xyz), 6), np.float32)
    every_other[:, ::2] = xyz
    return {
        "structured (read_pcd)": cloud,
        "contiguous float32 (N, 3)": np.ascontiguousarray(xyz),
        "float64 (N, 3)": xyz.astype(np.float64),
        "Fortran order": np.asfortranarray(xyz),
        "(N, 5) with extra columns": wide,
        "column stride 2": every_other[:, ::2],
        "float64 structured": np.rec.fromarrays([xyz[:, 0].astype(np.float64), xyz[:, 1].astype(np.float64),
                                                 xyz[:, 2].astype(np.float64)], names="x,y,z"),
    }


def test_vlp16_scan_matches_cpp_bit_for_bit_in_every_layout(vlp16, vlp16_reference):
    expected_ranges, expected_stats = vlp16_reference
    assert len(expected_ranges) == 900 and np.isfinite(expected_ranges).sum() > 450
    for name, points in layouts(vlp16).items():
        f = vlp16_filter()
        scan = f.process(points)
        assert scan.ranges.dtype == np.float32
        assert np.array_equal(scan.ranges, expected_ranges, equal_nan=True), name
        assert stats_list(f.stats) == expected_stats, name


def test_scan_fields_and_helpers(vlp16):
    f = vlp16_filter()
    scan = f.process(vlp16, stamp=12.5)
    assert scan.stamp == 12.5 and len(scan) == 900
    assert scan.angle_min == pytest.approx(-np.pi) and scan.angle_increment == pytest.approx(np.deg2rad(0.4))
    assert scan.angles()[1] == np.float32(scan.angle_min + scan.angle_increment)
    assert scan.hits().sum() == f.stats.filled_bins
    winners = f.winners
    hit = np.flatnonzero((winners != pff.NO_POINT) & (winners != pff.VIRTUAL_WALL))
    assert len(hit) == f.stats.filled_bins - f.stats.wall_bins
    # a winner's horizontal distance in the scan frame is its beam's range
    base, band, _ = f.classify(xyz_of(vlp16)[winners[hit]].astype(np.float32))
    assert np.allclose(np.hypot(base[:, 0], base[:, 1]), scan.ranges[hit], atol=1e-5)
    assert np.all(band == int(pff.Band.OBSTACLE))
    assert np.array_equal(f.scan_vector(), pff.to_scan_vector(scan, 0.4))
    assert f.T_base_scan.shape == (4, 4)


def test_returned_scan_is_a_copy_that_survives_the_next_frame(vlp16):
    f = vlp16_filter()
    first = f.process(vlp16)
    kept = first.ranges.copy()
    f.process(np.zeros((10, 3), np.float32))
    assert np.array_equal(first.ranges, kept, equal_nan=True)


def test_intensities_from_a_structured_field(vlp16):
    params = pff.PffParams.with_sensor_height(0.046)
    params.intensity_field = "intensity"
    f = pff.Filter(params)
    scan = f.process(vlp16)
    w = f.winners
    hit = np.flatnonzero(w < len(vlp16))
    assert np.array_equal(scan.intensities[hit], vlp16["intensity"][w[hit]].astype(np.float32))
    with pytest.raises(TypeError, match="structured"):
        f.process(xyz_of(vlp16).astype(np.float32))


def test_depth_image_matches_cpp_bit_for_bit(reference, data_dir):
    expected_ranges, expected_stats = reference_scan(
        reference("depth", data_dir / "kinect_grabber_depth_mm.pgm", data_dir / "kinect_grabber_intrinsics.xml"))
    depth = travkit.io.read_pgm(str(data_dir / "kinect_grabber_depth_mm.pgm")).pixels
    intrinsics = travkit.sensors.from_openni_xml((data_dir / "kinect_grabber_intrinsics.xml").read_text())
    params = pff.PffParams(robot_height_m=1.0, fov_deg=90.0,
                           T_base_sensor=travkit.make_pose(0, 0, 1.0, pitch=np.deg2rad(45.0))
                           @ travkit.sensors.T_body_optical())
    f = pff.DepthImageFilter(params, intrinsics)
    scan = f.process(depth)
    assert np.array_equal(scan.ranges, expected_ranges, equal_nan=True)
    assert stats_list(f.stats) == expected_stats
    # metres as float32 are the same numbers as millimetres times depth_scale in float32
    metres = depth.astype(np.float32) * np.float32(intrinsics.depth_scale)
    assert np.array_equal(f.process(metres).ranges, expected_ranges, equal_nan=True)
    # a strided view is copied into rows, same result
    padded = np.zeros((480, 1280), np.uint16)
    padded[:, ::2] = depth
    assert np.array_equal(f.process(padded[:, ::2]).ranges, expected_ranges, equal_nan=True)


def test_depth_image_bad_input():
    f = pff.DepthImageFilter(pff.PffParams(), travkit.sensors.kinect_preset())
    with pytest.raises(TypeError, match="uint16.*float32.*got float64"):
        f.process(np.zeros((480, 640)))
    with pytest.raises(TypeError, match="2D"):
        f.process(np.zeros(640, np.uint16))
    with pytest.raises(travkit.Error, match="image is 320 x 240 but the intrinsics are 640 x 480"):
        f.process(np.zeros((240, 320), np.uint16))


def test_bad_points_raise_type_errors_with_the_reason():
    f = pff.Filter()
    with pytest.raises(TypeError, match=r"shape \(N, 3\).*got shape \(10, 2\)"):
        f.process(np.zeros((10, 2), np.float32))
    with pytest.raises(TypeError, match="float32 or float64, got int32"):
        f.process(np.zeros((10, 3), np.int32))
    with pytest.raises(TypeError, match="numpy array"):
        f.process([[0.0, 0.0, 0.0]])
    with pytest.raises(TypeError, match="fields x, y and z"):
        f.process(np.zeros(4, dtype=[("x", "f4"), ("y", "f4")]))
    with pytest.raises(TypeError, match="must all be float32 or all float64"):
        f.process(np.zeros(4, dtype=[("x", "f4"), ("y", "f4"), ("z", "f8")]))


def test_nan_points_are_counted_and_nan_gravity_raises():
    f = pff.Filter(pff.PffParams.with_sensor_height(0.4))
    points = np.array([[1.0, 0.0, -0.2], [np.nan, 0.0, 0.0], [np.inf, 1.0, 0.0]], np.float32)
    scan = f.process(points)
    assert f.stats.dropped_invalid == 2 and f.stats.obstacle_points == 1
    assert np.nanmin(scan.ranges) == pytest.approx(1.0)
    with pytest.raises(travkit.Error, match="gravity"):
        f.process(points, gravity=[0.0, 0.0, 0.0])
    with pytest.raises(travkit.Error):
        f.process(points, gravity=[np.nan, 0.0, 9.81])
    levelled = f.process(points, gravity=[0.0, 0.0, 9.81])
    assert np.array_equal(levelled.ranges, scan.ranges, equal_nan=True)


def test_params_keywords_validation_and_repr():
    p = pff.PffParams(robot_height_m=0.3, fov_deg=180.0, no_return=pff.NoReturn.NAN)
    assert p.robot_height_m == pytest.approx(0.3) and p.fov_deg == 180.0
    text = repr(p)
    assert text.startswith("PffParams(robot_height_m=0.3, T_base_sensor=[[1.0, 0.0, 0.0, 0.0]")
    assert "fov_deg=180.0" in text and "no_return=NoReturn.NAN" in text
    assert p == pff.PffParams(robot_height_m=0.3, fov_deg=180.0, no_return=pff.NoReturn.NAN)
    assert p != pff.PffParams()
    assert p.as_dict()["resolution_deg"] == pytest.approx(0.4)
    with pytest.raises(travkit.Error, match=r"PffParams: fov_deg = 400 must be in \(0, 360\]"):
        pff.PffParams(fov_deg=400.0)
    with pytest.raises(ValueError, match="min_obstacle_height_m = 0.5 must be in"):
        pff.PffParams(min_obstacle_height_m=0.5)
    with pytest.raises(TypeError, match="unexpected keyword argument 'robot_height'"):
        pff.PffParams(robot_height=0.3)
    with pytest.raises(TypeError):
        pff.PffParams(fov_deg="wide")
    with pytest.raises(travkit.Error, match="last row"):
        pff.PffParams(T_base_sensor=np.zeros((4, 4)))
    p.fov_deg = -1.0  # attributes are plain fields; the filter checks them
    with pytest.raises(travkit.Error, match="fov_deg = -1"):
        pff.Filter(p)
    assert pff.PffParams.with_sensor_height(0.45).sensor_height_m == pytest.approx(0.45)


def test_gil_is_released_while_a_frame_is_filtered():
    rng = np.random.default_rng(7)
    points = rng.uniform(-5.0, 5.0, (3_000_000, 3)).astype(np.float32)
    points[:, 2] = -0.2
    f = pff.Filter(pff.PffParams.with_sensor_height(0.4))
    started, counted = threading.Event(), []

    def work():
        started.set()
        f.process(points)

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    count = 0
    while worker.is_alive():
        count += 1
    worker.join()
    # With the GIL held for the whole call this loop could not run while the
    # filter works (tens of milliseconds); released, it spins thousands of times.
    assert count > 1000
