# SPDX-License-Identifier: BSD-3-Clause
"""No leaks over many calls: resident memory stays flat over thousands of
frames, file reads and views (every call allocates and frees Python objects
and C++ buffers, so a missing release would grow by megabytes)."""
import numpy as np

import travkit


def resident_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4  # pages of 4 KiB


def test_resident_memory_is_flat_over_thousands_of_calls(data_dir):
    cloud = travkit.io.read_pcd(str(data_dir / "vlp16_indoor_room.pcd"))
    depth = travkit.io.read_pgm(str(data_dir / "kinect_grabber_depth_mm.pgm")).pixels
    f = travkit.pff.Filter(travkit.pff.PffParams.with_sensor_height(0.046))
    d = travkit.pff.DepthImageFilter(travkit.pff.PffParams(), travkit.sensors.kinect_preset())
    grid = travkit.mapping.OccupancyGrid(200, 200, 0.05)

    def calls():
        scan = f.process(cloud)
        _ = scan.ranges, f.winners, f.stats, repr(f.params)
        _ = d.process(depth).ranges
        _ = grid.log_odds, grid.probabilities()
        _ = travkit.io.read_pcd(str(data_dir / "vlp16_indoor_room.pcd"))
        try:
            travkit.pff.PffParams(fov_deg=0.0)
        except travkit.Error:
            pass

    for _ in range(200):  # warm-up: allocator pools and caches reach their size
        calls()
    before = resident_kib()
    for _ in range(3000):
        calls()
    grown = resident_kib() - before
    # one leaked 900-beam scan per call would be 10 MiB, one leaked cloud 1 GiB
    assert grown < 2048, f"resident memory grew by {grown} KiB over 3000 calls"
