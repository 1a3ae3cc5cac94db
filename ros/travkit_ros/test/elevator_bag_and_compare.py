#!/usr/bin/python3
"""Synthesises elevator rides as sensor_msgs/Imu + sensor_msgs/FluidPressure
(there is no bundled real IMU log of a ride), writes them to a bag, plays
it with `rosbag play` into a floor_node with ~use_imu, and compares every
`elevator_rides` line with the library's own detector on the same messages
(travkit_ros_elevator_reference), character for character.

The physics of a ride, for a user standing in the car: at rest, a 1 s pulse
of +-1 m/s^2, a cruise at 1 m/s, the opposite pulse, at rest again; the
accelerometer reads the specific force (gravity included, REP 145) with
0.02 m/s^2 of noise at 100 Hz, the barometer the hypsometric pressure of
the car's height with 1 Pa of noise at 10 Hz (about 11.8 Pa/m). The first
two rides come with an orientation (the IMU tilted and turned, the force
in its own frame); the last two without one (orientation_covariance[0] =
-1), the IMU mounted with its +x up, which the node is told with
~imu_up_x/y/z. After the first ride a NaN acceleration and a stamp 1000 s
back ride along: both must be dropped and the later rides still match.

Also checks on the master that a floor_node without ~use_imu (the plain
run's) subscribes to nothing but its pressure and publishes no rides.

Run with /usr/bin/python3 inside a master started by roscore_test.sh.
Exit status 0 when everything matches.
"""
import argparse
import math
import random
import subprocess
import sys
import threading

import numpy as np
import rosbag
import rosgraph
import rospy
from bag_play import play_bag, wait_connected
from sensor_msgs.msg import FluidPressure, Imu
from std_msgs.msg import String

G = 9.80665            # [m/s^2]
P0 = 101325.0          # [Pa] at the ground floor
SCALE_HEIGHT = 287.05 * 293.15 / G  # [m] isothermal air column, ~8581 m: 11.8 Pa/m
T0_NS = 1700000000 * 10**9          # first stamp [ns]
IMU_PERIOD_NS = 10 * 10**6          # 100 Hz
PRESSURE_PERIOD_NS = 100 * 10**6    # 10 Hz, 5 ms after an Imu stamp
PRESSURE_OFFSET_NS = 5 * 10**6
STILL_S = 15.0
# (direction, cruise [s]) per ride; each ride is 1 s pulse, cruise at 1 m/s, 1 s pulse.
RIDES = [(+1, 10.0), (-1, 10.0), (+1, 6.0), (-1, 16.0)]
WITH_ORIENTATION = 2   # the first rides with an orientation, the rest without
UP_IN_IMU = (1.0, 0.0, 0.0)  # the Imu's axis up when there is no orientation


def profile():
    """Pieces of constant acceleration (t_from [s after T0], duration [s], a [m/s^2]), the
    rides' (t_from, t_to, height [m]) and the end time."""
    pieces, rides, t = [], [], 20.0  # 20 s at rest first: the resting value is learned
    for direction, cruise in RIDES:
        start = t
        for duration, a in ((1.0, direction * 1.0), (cruise, 0.0), (1.0, -direction * 1.0)):
            pieces.append((t, duration, a))
            t += duration
        rides.append((start, t, direction * (1.0 + cruise)))
        t += STILL_S
    return pieces, rides, t


def state(pieces, t):
    """Acceleration, speed, height at t [s after T0]."""
    v = h = 0.0
    for t_from, duration, a in pieces:
        if t <= t_from:
            break
        dt = min(t - t_from, duration)
        h += v * dt + 0.5 * a * dt * dt
        v += a * dt
        if t < t_from + duration:
            return a, v, h
    return 0.0, v, h


def rotation(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = math.cos(roll), math.sin(roll), math.cos(pitch), math.sin(pitch), math.cos(yaw), math.sin(yaw)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def quaternion(r):
    """Rotation matrix -> (x, y, z, w), for a rotation well away from 180 degrees."""
    w = 0.5 * math.sqrt(1.0 + r[0, 0] + r[1, 1] + r[2, 2])
    return ((r[2, 1] - r[1, 2]) / (4 * w), (r[0, 2] - r[2, 0]) / (4 * w), (r[1, 0] - r[0, 1]) / (4 * w), w)


def synthesise():
    """Messages in bag order: (bag time [ns], row) with row ('imu', stamp_ns, ax, ay, az, qx, qy, qz, qw, cov0)
    or ('pressure', stamp_ns, pa); and the true rides."""
    rng = random.Random(20240601)
    pieces, rides, end = profile()
    switch_s = rides[WITH_ORIENTATION - 1][1] + STILL_S / 2  # between rides: orientation on, then off
    r_world_imu = rotation(math.radians(4.0), math.radians(-3.0), math.radians(40.0))
    q = quaternion(r_world_imu)
    rows = []
    n_imu = int(end * 1e9) // IMU_PERIOD_NS
    for k in range(n_imu):
        stamp = T0_NS + k * IMU_PERIOD_NS
        t = (stamp - T0_NS) * 1e-9
        a = state(pieces, t)[0]
        f_world = np.array([rng.gauss(0, 0.02), rng.gauss(0, 0.02), G + a + rng.gauss(0, 0.02)])
        if t < switch_s:
            f = r_world_imu.T @ f_world
            row = ("imu", stamp, float(f[0]), float(f[1]), float(f[2])) + tuple(float(c) for c in q) + (0.0001,)
        else:  # the Imu's +x up, no orientation
            row = ("imu", stamp, float(f_world[2]), float(f_world[0]), float(f_world[1]), 0.0, 0.0, 0.0, 0.0, -1.0)
        rows.append((stamp, row))
    n_pressure = int(end * 1e9) // PRESSURE_PERIOD_NS
    for j in range(n_pressure):
        stamp = T0_NS + PRESSURE_OFFSET_NS + j * PRESSURE_PERIOD_NS
        h = state(pieces, (stamp - T0_NS) * 1e-9)[2]
        rows.append((stamp, ("pressure", stamp, P0 * math.exp(-h / SCALE_HEIGHT) + rng.gauss(0, 1.0))))
    # The two bad Imu messages, at rest after the first ride.
    nan_at = T0_NS + int((rides[0][1] + 5.0) * 1e9) + 3 * 10**6
    rows.append((nan_at, ("imu", nan_at, 0.0, 0.0, float("nan"), q[0], q[1], q[2], q[3], 0.0001)))
    back_at = T0_NS + int((rides[0][1] + 9.0) * 1e9) + 7 * 10**6
    back = rows[(back_at - T0_NS) // IMU_PERIOD_NS][1]
    rows.append((back_at, ("imu", back[1] - 1000 * 10**9) + back[2:]))
    rows.sort(key=lambda r: r[0])  # stable: equal bag times keep their order
    return rows, rides


def to_stamp(ns):
    return rospy.Time(ns // 10**9, ns % 10**9)


def message(row):
    if row[0] == "pressure":
        m = FluidPressure()
        m.header.stamp = to_stamp(row[1])
        m.header.frame_id = "barometer"
        m.fluid_pressure = row[2]
        return m
    m = Imu()
    m.header.stamp = to_stamp(row[1])
    m.header.frame_id = "imu"
    m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z = row[2:5]
    m.orientation.x, m.orientation.y, m.orientation.z, m.orientation.w = row[5:9]
    m.orientation_covariance = [row[9]] + [0.0] * 8
    m.angular_velocity_covariance = [0.0] * 9
    m.linear_acceleration_covariance = [0.0] * 9
    return m


def csv_line(row):
    if row[0] == "pressure":
        return "pressure,%d,%d,%r" % (row[1] // 10**9, row[1] % 10**9, row[2])
    return "imu,%d,%d,%s" % (row[1] // 10**9, row[1] % 10**9, ",".join(repr(v) for v in row[2:]))


def check_subscriptions(plain, elevator, ns):
    """The plain floor_node: only `pressure`, no `elevator_rides`; the one with ~use_imu: both inputs."""
    publishers, subscribers, _ = rosgraph.Master("/elevator_compare").getSystemState()
    subscribed = lambda node: sorted(t for t, nodes in subscribers if node in nodes)
    published = lambda node: sorted(t for t, nodes in publishers if node in nodes)
    failures = 0
    if subscribed(plain) != ["/pressure"] or any(t.endswith("elevator_rides") for t in published(plain)):
        print("FAIL: %s without ~use_imu subscribes %s and publishes %s" % (plain, subscribed(plain), published(plain)))
        failures += 1
    else:
        print("elevator test: %s without ~use_imu subscribes only %s, publishes no elevator_rides"
              % (plain, subscribed(plain)))
    want = sorted([ns + "/imu", ns + "/pressure"])
    if subscribed(elevator) != want or ns + "/elevator_rides" not in published(elevator):
        print("FAIL: %s with ~use_imu subscribes %s (want %s) and publishes %s"
              % (elevator, subscribed(elevator), want, published(elevator)))
        failures += 1
    return failures


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reference", required=True, help="travkit_ros_elevator_reference")
    ap.add_argument("--bag", required=True, help="where to write the bag")
    ap.add_argument("--csv", required=True, help="where to write the same messages for the reference")
    ap.add_argument("--ns", default="/elevator", help="the namespace of the floor_node with ~use_imu")
    ap.add_argument("--plain-node", default="/floor_node", help="a floor_node without ~use_imu")
    ap.add_argument("--rate", type=float, default=5.0, help="rosbag play -r")
    args = ap.parse_args()

    rows, rides = synthesise()
    with open(args.csv, "w") as f:
        for _, row in rows:
            f.write(csv_line(row) + "\n")
    with rosbag.Bag(args.bag, "w") as bag:
        for bag_ns, row in rows:
            bag.write(args.ns + ("/pressure" if row[0] == "pressure" else "/imu"), message(row), t=to_stamp(bag_ns))
    reference = subprocess.run([args.reference, args.csv] + [repr(c) for c in UP_IN_IMU], check=True,
                               capture_output=True, text=True).stdout
    expected = [l for l in reference.splitlines() if l.startswith("t_start=")]
    final = [l for l in reference.splitlines() if l.startswith("final ")]
    span_s = (rows[-1][0] - rows[0][0]) * 1e-9
    print("elevator test: %d messages over %.0f s, %d rides synthesised; the library finds %d (%s); "
          "bag played at %gx (~%.0f s)" % (len(rows), span_s, len(rides), len(expected),
                                           final[0] if final else "no final line", args.rate, span_s / args.rate))
    failures = 0
    # The synthesis itself: the library must find the rides that were made, checked by the barometer.
    for i, (t_from, t_to, height) in enumerate(rides):
        line = expected[i] if i < len(expected) else ""
        fields = dict(kv.split("=") for kv in line.split())
        if not line or abs(float(fields["height_m"]) - height) > 0.5 or fields["barometric_height_m"] == "none" \
                or abs(float(fields["barometric_height_m"]) - height) > 1.0:
            print("FAIL: synthetic ride %d (%+.1f m, %.0f-%.0f s) is not what the library found: '%s'"
                  % (i, height, t_from, t_to, line))
            failures += 1
    if len(expected) != len(rides):
        print("FAIL: the library found %d rides, %d were synthesised" % (len(expected), len(rides)))
        failures += 1

    rospy.init_node("elevator_compare", anonymous=True, disable_signals=True)
    failures += check_subscriptions(args.plain_node, args.ns + "/floor_node", args.ns)
    lock = threading.Lock()
    got = []

    def on_ride(m):
        with lock:
            got.append(m.data)

    sub = rospy.Subscriber(args.ns + "/elevator_rides", String, on_ride, queue_size=None)
    if not wait_connected([sub]):
        print("FAIL: %s/elevator_rides did not connect within 20 s" % args.ns)
        return 1

    def all_arrived():
        with lock:
            return len(got) >= len(expected)

    print("elevator test: played in %.1f s" % play_bag(args.bag, args.rate, all_arrived))
    with lock:
        got = list(got)
    if got != expected:
        failures += 1
        print("FAIL: the rides differ from the library's (%d published, %d expected):" % (len(got), len(expected)))
        for i in range(max(len(got), len(expected))):
            print("  ride %d:\n    node:    %s\n    library: %s" % (i, got[i] if i < len(got) else "(none)",
                                                                    expected[i] if i < len(expected) else "(none)"))
    else:
        print("elevator test: %d rides, identical to the library's:" % len(got))
        for line in got:
            print("  " + line)
    rospy.signal_shutdown("done")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
