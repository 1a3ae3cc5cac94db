#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Floors from a barometer log: a CSV of time [s] and pressure [Pa].

Feeds the whole log to the barometric floor estimator at once (numpy
arrays in, one floor id per sample and the changes of floor out) and
prints every change: when, how high, stairs or elevator.

    python3 floors_from_csv.py --data tests/data [--csv baro/pa/falcon_mudd_a_4_11.csv]
"""
import argparse
import pathlib

import numpy as np

import travkit


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default="tests/data", help="the bundled data folder")
    parser.add_argument("--csv", default="baro/pa/falcon_mudd_a_4_11.csv", help="log under --data: time_s,pressure_pa")
    parser.add_argument("--out", default=None, help="unused; accepted so every example runs the same way")
    args = parser.parse_args()

    t_s, pressure_pa = np.loadtxt(pathlib.Path(args.data) / args.csv, delimiter=",", skiprows=1, unpack=True)
    estimator = travkit.floors.BarometricFloorEstimator()
    result = estimator.update_many(t_s, pressure_pa)
    changes = list(result["transitions"])
    last = estimator.finish()  # the data ended: a change still in progress, reported as tentative
    if last is not None:
        changes.append(last)

    for c in changes:
        how = "elevator" if c.kind == travkit.floors.TransitionKind.ELEVATOR else "stairs"
        print(f"{c.t_start_s - t_s[0]:7.0f} s to {c.t_end_s - t_s[0]:7.0f} s: floor {c.from_floor} -> "
              f"{c.to_floor}, {c.height_change_m:+.1f} m by {how}, up to {c.peak_speed_mps:.1f} m/s"
              + (" (tentative)" if c.tentative else ""))
    on_floor = result["floor"] >= 0
    print(f"{len(t_s)} samples, {on_floor.mean():.0%} of them on a known floor; "
          f"{len(estimator.floors)} floors found")
    if not changes:
        raise SystemExit("expected at least one change of floor in this log")


if __name__ == "__main__":
    main()
