# SPDX-License-Identifier: BSD-3-Clause
"""travkit.pff floor calibration: the floor of the bundled frames found from
numpy arrays in every layout with one result, levelling PFF so that no
virtual wall appears; errors with the library's messages."""
import numpy as np
import pytest

import travkit

pff = travkit.pff


@pytest.fixture(scope="module")
def vlp16(data_dir):
    return travkit.io.read_pcd(str(data_dir / "vlp16_indoor_room.pcd"))


def xyz_of(cloud):
    return np.stack([cloud["x"], cloud["y"], cloud["z"]], axis=1)


def test_vlp16_floor_in_every_layout(vlp16):
    structured = pff.calibrate_floor(vlp16)
    assert structured.found
    # The C++ test (test_floor_calibration_real.cpp) and a height histogram: 4.4-4.6 cm.
    assert structured.height_m == pytest.approx(0.046, abs=0.01)
    assert structured.tilt_deg < 1.0
    for layout in (xyz_of(vlp16).astype(np.float32), xyz_of(vlp16).astype(np.float64),
                   np.asfortranarray(xyz_of(vlp16).astype(np.float32))):
        other = pff.calibrate_floor(layout)
        assert other.height_m == structured.height_m
        assert np.array_equal(other.normal, structured.normal)
        assert other.inliers == structured.inliers


def test_levelled_filter_has_no_wall(vlp16):
    floor = pff.FloorCalibrator().fit(vlp16)
    params = pff.with_floor(pff.PffParams(), floor, (1.0, 0.0, 0.0))
    assert params.sensor_height_m == pytest.approx(floor.height_m)
    f = pff.Filter(params)
    f.process(vlp16)
    assert f.stats.wall_bins == 0
    assert f.stats.hole_points_in_blind_zone > 500
    reasons = f.wall_reasons
    assert reasons.dtype == np.uint8 and reasons.shape == (900,)
    assert not np.any(reasons == int(pff.WallReason.NO_FLOOR_FIXED))
    # The paper's rule walls the floor reflections.
    paper = pff.PffParams(T_base_sensor=params.T_base_sensor, ground_slope_deg=0.0,
                          blind_hole_depth_m=params.hole_depth_m, skip_blind_zone_rays=False)
    g = pff.Filter(paper)
    g.process(vlp16)
    assert g.stats.wall_bins > 100
    assert np.count_nonzero(g.wall_reasons == int(pff.WallReason.NO_FLOOR_FIXED)) == g.stats.walls_without_floor


def test_depth_image_floor(data_dir):
    depth = travkit.io.read_pgm(str(data_dir / "kinect_grabber_depth_mm.pgm")).pixels
    intrinsics = travkit.sensors.from_openni_xml((data_dir / "kinect_grabber_intrinsics.xml").read_text())
    params = pff.FloorCalibrationParams(up_in_sensor=(0, -1, 0), forward_in_sensor=(0, 0, 1), max_tilt_deg=60.0)
    floor = pff.FloorCalibrator(params).fit_depth(depth, intrinsics)
    assert floor.found
    # The table top the camera looks down on, 46-47 deg below its axis.
    assert floor.pitch_deg == pytest.approx(46.5, abs=2.0)
    assert 0.6 < floor.height_m < 0.8
    with pytest.raises(TypeError, match="uint16.*float32"):
        pff.FloorCalibrator(params).fit_depth(depth.astype(np.float64), intrinsics)


def test_tracker_and_errors(vlp16):
    tracker = pff.FloorTracker(pff.FloorTrackerParams(smoothing=0.5))
    for _ in range(4):
        plane = tracker.update(vlp16)
    assert plane.found and tracker.full_fits == 1 and tracker.frames == 4
    assert plane.height_m == pytest.approx(0.044, abs=0.01)
    with pytest.raises(travkit.Error, match="max_tilt_deg"):
        pff.FloorCalibrationParams(max_tilt_deg=0.0)
    with pytest.raises(travkit.Error, match="smoothing"):
        pff.FloorTrackerParams(smoothing=0.0)
    with pytest.raises(travkit.Error, match="gravity"):
        pff.calibrate_floor(vlp16, gravity=(0.0, 0.0, 0.0))
    with pytest.raises(TypeError, match="unexpected keyword"):
        pff.FloorCalibrationParams(height=1.0)
    with pytest.raises(TypeError):
        pff.calibrate_floor(np.zeros((10, 2), np.float32))
    nan_cloud = np.full((100, 3), np.nan, np.float32)
    assert not pff.calibrate_floor(nan_cloud).found
    assert "FloorCalibrationParams(up_in_sensor=" in repr(pff.FloorCalibrationParams())
