#!/usr/bin/python3
"""Builds a bag of sensor_msgs/FluidPressure from a bundled barometer log,
plays it with `rosbag play` into floor_node, and compares what the node
publishes with the library's own result on the same log
(travkit_ros_floor_reference): every `floor_events` line, and the count,
last value and highest value of `floor` / `floor_height`, exactly.

Two malformed messages ride along in the bag: a NaN pressure and a stamp
that goes back 1000 s. The estimator must drop both without a trace, so the
events must still equal the reference's on the clean log; the caller checks
the node's log for the two errors.

Run with /usr/bin/python3 (Debian's rospy and rosbag) inside a master
started by roscore_test.sh. Exit status 0 when everything matches.
"""
import argparse
import math
import os
import subprocess
import sys
import threading

import rosbag
import rospy
from bag_play import play_bag, wait_connected
from sensor_msgs.msg import FluidPressure
from std_msgs.msg import Float64, Int32, String


def split_stamp(text):
    """'1516449689.25' -> (1516449689, 250000000), as floor_reference.cpp does."""
    whole, _, fraction = text.strip().partition(".")
    return int(whole), int((fraction + "000000000")[:9])


def read_log(path):
    rows = []
    with open(path) as f:
        next(f)  # header
        for line in f:
            t, p = line.strip().split(",")[:2]
            rows.append((split_stamp(t), float(p)))
    return rows


def pressure_message(stamp, pressure_pa):
    m = FluidPressure()
    m.header.stamp = stamp
    m.header.frame_id = "barometer"
    m.fluid_pressure = pressure_pa
    m.variance = 0.0
    return m


def write_bag(path, rows, nan_after, backwards_after):
    """The log as messages, bag time = stamp; the two bad messages come 1 ms
    (bag time) after rows nan_after and backwards_after."""
    with rosbag.Bag(path, "w") as bag:
        for i, ((sec, nsec), p) in enumerate(rows):
            stamp = rospy.Time(sec, nsec)
            bag.write("/pressure", pressure_message(stamp, p), t=stamp)
            after = stamp + rospy.Duration(0, 1000000)
            if i == nan_after:
                bag.write("/pressure", pressure_message(after, float("nan")), t=after)
            if i == backwards_after:
                bag.write("/pressure", pressure_message(stamp - rospy.Duration(1000), p), t=after)


def parse_reference(text):
    events, final = [], None
    for line in text.splitlines():
        if line.startswith("kind="):
            events.append(line)
        elif line.startswith("final "):
            final = dict(kv.split("=") for kv in line.split()[1:])
    if final is None:
        raise SystemExit("FAIL: the reference printed no 'final' line:\n" + text)
    return events, final


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reference", required=True, help="travkit_ros_floor_reference")
    ap.add_argument("--log", required=True, help="time_s,pressure_pa CSV (tests/data/baro/pa/)")
    ap.add_argument("--bag", required=True, help="where to write the bag")
    ap.add_argument("--rate", type=float, default=2000.0, help="rosbag play -r")
    args = ap.parse_args()

    reference = subprocess.run([args.reference, args.log], check=True, capture_output=True, text=True).stdout
    expected_events, final = parse_reference(reference)
    expected_floor_messages = int(final["floor_messages"])

    rows = read_log(args.log)
    write_bag(args.bag, rows, nan_after=100, backwards_after=200)
    span_s = (rows[-1][0][0] - rows[0][0][0])
    print("floor test: %s, %d samples over %.1f h, %d events expected; bag played at %gx (~%.0f s)"
          % (os.path.basename(args.log), len(rows), span_s / 3600.0, len(expected_events), args.rate,
             span_s / args.rate))

    rospy.init_node("floor_compare", anonymous=True, disable_signals=True)
    lock = threading.Lock()
    events, floors, heights = [], [], []

    def on_event(m):
        with lock:
            events.append(m.data)

    def on_floor(m):
        with lock:
            floors.append(m.data)

    def on_height(m):
        with lock:
            heights.append(m.data)

    subs = [rospy.Subscriber("/floor_events", String, on_event, queue_size=None),
            rospy.Subscriber("/floor", Int32, on_floor, queue_size=None),
            rospy.Subscriber("/floor_height", Float64, on_height, queue_size=None)]
    if not wait_connected(subs):
        print("FAIL: floor_node's topics did not connect within 20 s")
        return 1

    def all_arrived():
        with lock:
            return len(floors) >= expected_floor_messages and len(heights) >= expected_floor_messages \
                and len(events) >= len(expected_events)

    print("floor test: played in %.1f s" % play_bag(args.bag, args.rate, all_arrived))

    failures = 0
    with lock:
        got_events, got_floors, got_heights = list(events), list(floors), list(heights)
    if got_events != expected_events:
        failures += 1
        print("FAIL: the events differ from the library's (%d published, %d expected); the first difference:"
              % (len(got_events), len(expected_events)))
        for i in range(max(len(got_events), len(expected_events))):
            g = got_events[i] if i < len(got_events) else "(none)"
            e = expected_events[i] if i < len(expected_events) else "(none)"
            if g != e:
                print("  event %d:\n    node:    %s\n    library: %s" % (i, g, e))
                break
    else:
        kinds = {k: sum(1 for e in got_events if ("kind=%s " % k) in e) for k in ("stairs", "elevator")}
        print("floor test: %d events, identical to the library's (%d stairs, %d elevator)"
              % (len(got_events), kinds["stairs"], kinds["elevator"]))
    if len(got_floors) != expected_floor_messages or len(got_heights) != expected_floor_messages:
        failures += 1
        print("FAIL: %d floor and %d floor_height messages, %d expected"
              % (len(got_floors), len(got_heights), expected_floor_messages))
    elif expected_floor_messages > 0:
        want_floor, want_height, want_max = int(final["floor"]), float(final["height_m"]), float(final["max_height_m"])
        if got_floors[-1] != want_floor or got_heights[-1] != want_height or max(got_heights) != want_max \
                or not all(math.isfinite(h) for h in got_heights):
            failures += 1
            print("FAIL: last floor %d height %r, highest %r; the library: %d, %r, %r"
                  % (got_floors[-1], got_heights[-1], max(got_heights), want_floor, want_height, want_max))
        else:
            print("floor test: %d floor / floor_height messages; last floor %d at %.3f m, highest %.3f m, as the "
                  "library" % (len(got_floors), got_floors[-1], got_heights[-1], max(got_heights)))
    rospy.signal_shutdown("done")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
