#!/usr/bin/env python3
"""Writes the time_s,pressure_pa CSVs that floor_log reads (tests/data/baro/pa/)
from the source files next to this script, which are kept byte-identical.

  everest:  created_at (UTC) -> Unix seconds; field1 is already Pa.
  falcon911: created_at (ISO, UTC) -> Unix seconds; baro_pressure kPa -> Pa;
             rows whose pressure is the -1 placeholder are left out.
  pressureobs: Unix seconds and hPa -> Pa.

Run from anywhere: python3 tests/data/baro/convert.py
"""
import csv
import datetime
import os

HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "pa")


def unix(text):
    text = text.replace(" UTC", "+00:00").replace("Z", "+00:00")
    return datetime.datetime.fromisoformat(text).timestamp()


def write(name, rows):
    os.makedirs(OUT, exist_ok=True)
    with open(os.path.join(OUT, name), "w", newline="\n") as f:
        f.write("time_s,pressure_pa\n")
        for t, p in rows:
            f.write(f"{t:.3f},{p:.2f}\n")


def main():
    with open(os.path.join(HERE, "everestrun2018_bmp180_marriott_stairs.csv"), newline="") as f:
        write("everest_stairs.csv", [(unix(r["created_at"]), float(r["field1"])) for r in csv.DictReader(f)])
    for trial in ("gsb_b_1_8", "mudd_a_4_11", "ssw_a_1_11"):
        with open(os.path.join(HERE, f"falcon911_phone_elevator_{trial}.csv"), newline="") as f:
            rows = [(unix(r["created_at"]), 1000.0 * float(r["baro_pressure"])) for r in csv.DictReader(f)]
        write(f"falcon_{trial}.csv", [(t, p) for t, p in rows if p > 0.0])
    for name in ("20min", "tonga_wave"):
        with open(os.path.join(HERE, f"pressureobs_s9plus_stationary_{name}.csv"), newline="") as f:
            rows = [(float(a), 100.0 * float(b)) for a, b in csv.reader(f) if a.strip()]
        write(f"s9plus_stationary_{name}.csv", rows)


if __name__ == "__main__":
    main()
