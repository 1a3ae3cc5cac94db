#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""A PCD frame to a laser scan, plotted.

The Point-cloud Fast Filter keeps, per angle bin, the nearest point the
robot could hit. This reads the bundled VLP-16 frame, filters it and draws
the points by band with the scan over them: with matplotlib when it is
installed, otherwise as a PGM picture drawn with numpy and travkit.io.

    python3 pff_scan_from_pcd.py --data tests/data --out /tmp/pff
"""
import argparse
import pathlib

import numpy as np

import travkit


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="tests/data", help="folder holding vlp16_indoor_room.pcd")
    parser.add_argument("--out", default=".", help="folder for the picture")
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    cloud = travkit.io.read_pcd(str(pathlib.Path(args.data) / "vlp16_indoor_room.pcd"))  # structured: x, y, z, ...
    # The mounting from the data: the floor plane, the sensor's height above it
    # (4.4 cm: the VLP-16 stands on the floor), roll and pitch; h_r = 0.40 m.
    floor = travkit.pff.calibrate_floor(cloud)
    print(f"floor {floor.height_m:.3f} m below the sensor, roll {floor.roll_deg:.2f} deg, "
          f"pitch {floor.pitch_deg:.2f} deg, {floor.inliers} of {floor.candidates} points")
    params = travkit.pff.with_floor(travkit.pff.PffParams(robot_height_m=0.40), floor, (1.0, 0.0, 0.0))
    pff = travkit.pff.Filter(params)
    scan = pff.process(cloud)  # the array is read in place
    hits = scan.hits()
    print(f"{len(cloud)} points -> {hits.sum()} of {len(scan)} beams hit, "
          f"{pff.stats.wall_bins} virtual walls; nearest {scan.ranges[hits].min():.2f} m")

    angles = scan.angles()
    scan_xy = np.stack([scan.ranges[hits] * np.cos(angles[hits]), scan.ranges[hits] * np.sin(angles[hits])], 1)
    xyz = np.stack([cloud["x"], cloud["y"], cloud["z"]], 1).astype(np.float32)
    base, band, _ = pff.classify(xyz)
    obstacle = band == int(travkit.pff.Band.OBSTACLE)

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        plt = None
    if plt is not None:
        fig, ax = plt.subplots(figsize=(7, 7))
        ax.scatter(base[~obstacle, 0], base[~obstacle, 1], s=0.3, c="0.7", label="other points")
        ax.scatter(base[obstacle, 0], base[obstacle, 1], s=0.5, c="tab:orange", label="obstacle band")
        ax.plot(scan_xy[:, 0], scan_xy[:, 1], ".", ms=2, c="tab:blue", label="scan")
        ax.set_aspect("equal")
        ax.set_xlim(-8, 8)
        ax.set_ylim(-8, 8)
        ax.legend(loc="upper right")
        path = out / "pff_scan.png"
        fig.savefig(path, dpi=100)
    else:
        # A top view without matplotlib: 2 cm pixels over +-8 m, +x right, +y up.
        size, pixel_m = 800, 0.02
        image = np.full((size, size), 255, np.uint16)

        def draw(points_xy, value):
            col = np.floor(points_xy[:, 0] / pixel_m + size / 2).astype(int)
            row = np.floor(size / 2 - points_xy[:, 1] / pixel_m).astype(int)
            inside = (col >= 0) & (col < size) & (row >= 0) & (row < size)
            image[row[inside], col[inside]] = value

        draw(base[~obstacle, :2], 200)
        draw(base[obstacle, :2], 120)
        draw(scan_xy, 0)
        path = out / "pff_scan.pgm"
        travkit.io.write_pgm(str(path), image, maxval=255)
    print(f"picture: {path}")
    if hits.sum() < len(scan) // 2:
        raise SystemExit("implausible scan for this room")


if __name__ == "__main__":
    main()
