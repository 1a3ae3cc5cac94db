#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""What the Python binding adds to the C++ call, for the bundled VLP-16 frame
(a C-contiguous (N, 3) float32 array, the C++ side a std::vector of packed
float triples: the same bytes) and the bundled 640 x 480 Kinect depth image
(uint16 millimetres, both sides).

Each round times the C++ call in travkit_py_reference (median of RUNS calls)
and the binding in this process (median of RUNS calls), alternating so both
see the same machine load; the figure per side is the best round's median.

    PYTHONPATH=build/release/python python3 python/benchmarks/bench_binding.py \
        --reference build/release/python/travkit_py_reference --data tests/data
"""
import argparse
import pathlib
import platform
import statistics
import subprocess
import time

import numpy as np

import travkit


def median_ns(call, runs):
    call()
    times = []
    for _ in range(runs):
        start = time.perf_counter_ns()
        call()
        times.append(time.perf_counter_ns() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", required=True, help="path of travkit_py_reference")
    parser.add_argument("--data", default="tests/data")
    parser.add_argument("--runs", type=int, default=2000)
    parser.add_argument("--rounds", type=int, default=5)
    args = parser.parse_args()
    data = pathlib.Path(args.data)

    cloud = travkit.io.read_pcd(str(data / "vlp16_indoor_room.pcd"))
    xyz = np.ascontiguousarray(np.stack([cloud["x"], cloud["y"], cloud["z"]], 1), dtype=np.float32)
    pff = travkit.pff.Filter(travkit.pff.PffParams.with_sensor_height(0.046))
    depth = travkit.io.read_pgm(str(data / "kinect_grabber_depth_mm.pgm")).pixels
    intrinsics = travkit.sensors.from_openni_xml((data / "kinect_grabber_intrinsics.xml").read_text())
    params = travkit.pff.PffParams(robot_height_m=1.0, fov_deg=90.0,
                                   T_base_sensor=travkit.make_pose(0, 0, 1.0, pitch=np.deg2rad(45.0))
                                   @ travkit.sensors.T_body_optical())
    depth_filter = travkit.pff.DepthImageFilter(params, intrinsics)

    cases = {
        f"VLP-16 frame, {len(xyz)} points": (lambda: pff.process(xyz),
                                             ["bench-pff", data / "vlp16_indoor_room.pcd"]),
        "640 x 480 depth image (uint16)": (lambda: depth_filter.process(depth),
                                           ["bench-depth", data / "kinect_grabber_depth_mm.pgm",
                                            data / "kinect_grabber_intrinsics.xml"]),
    }
    print(f"machine: {platform.processor() or platform.machine()}, {platform.python_implementation()} "
          f"{platform.python_version()}, numpy {np.__version__}, travkit {travkit.__version__}")
    for name, (binding, command) in cases.items():
        cpp, py = [], []
        for _ in range(args.rounds):
            out = subprocess.run([args.reference, *map(str, command), str(args.runs)], check=True,
                                 capture_output=True, text=True).stdout
            cpp.append(float(out))
            py.append(median_ns(binding, args.runs))
        best_cpp, best_py = min(cpp), min(py)
        print(f"{name}: C++ {best_cpp / 1e3:.1f} us, Python {best_py / 1e3:.1f} us, "
              f"binding adds {100.0 * (best_py - best_cpp) / best_cpp:+.1f} % "
              f"({(best_py - best_cpp) / 1e3:+.1f} us)")


if __name__ == "__main__":
    main()
