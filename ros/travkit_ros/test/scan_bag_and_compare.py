#!/usr/bin/python3
"""Writes a bag of the bundled frames, plays it with `rosbag play` into
pff_node and depth_pff_node (and, with --tf, a pff_node with ~target_frame),
and checks every scan they publish against the library's own result for the
same frame (travkit_ros_scan_reference), float for float, and every ~stats
line against the library's FrameStats. Run by roscore_test.sh, which starts
the master and the nodes.

The bag, in bag time (= each message's header stamp order):
  /points                    the VLP-16 frame 20 times, 50 ms apart, then a
                             truncated copy and one more good one;
  /camera/depth/camera_info, the Kinect frame (big-endian 16UC1, 6 bytes of
  /camera/depth/image_raw    row padding) 10 times, each CameraInfo 20 ms
                             before its image;
  /tf_points (--tf)          the VLP-16 frame 10 times in frame 'velodyne',
                             then one in a frame tf does not know, then a good one.
For --tf this script also publishes the static transform base_link ->
velodyne on /tf_static (latched), as a robot's static_transform_publisher would.

Exit status: 0 when every check passed, 1 otherwise (each failure printed)."""
import argparse
import math
import subprocess
import sys
import threading
import time

import rosbag
import rospy
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import LaserScan
from std_msgs.msg import String

from bag_play import wait_connected
from scan_messages import depth_messages, parse_stats, read_pcd, reference, same_ranges

# base_link -> velodyne for the tf part: off-centre, turned and slightly
# tilted, so that a node ignoring any part of it gives another scan.
TF_TRANSLATION = (0.12, -0.05, 0.45)
TF_ROLL, TF_PITCH, TF_YAW = -0.004, 0.008, 0.5
UNKNOWN_FRAME = "lidar_without_tf"


def quaternion(roll, pitch, yaw):
    """x, y, z, w of Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


class Collector:
    """Messages on one topic, by header stamp (scans) or in order (stats)."""

    def __init__(self, topic, kind):
        self.lock = threading.Lock()
        self.by_stamp, self.lines = {}, []
        self.subscriber = rospy.Subscriber(topic, kind, self.on_message, queue_size=500)

    def on_message(self, msg):
        with self.lock:
            if isinstance(msg, String):
                self.lines.append(parse_stats(msg.data))
            else:
                self.by_stamp[msg.header.stamp.to_nsec()] = msg

    def wait_for(self, stamps, timeout_s):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            with self.lock:
                if all(s.to_nsec() in self.by_stamp for s in stamps):
                    return True
            time.sleep(0.02)
        return False

    def get(self, stamp):
        with self.lock:
            return self.by_stamp.get(stamp.to_nsec())

    def stats(self):
        with self.lock:
            return list(self.lines)


def check_scans(name, collector, stamps, expected, frame_id, failures, hits_range, min_hits):
    """Every stamp's scan equals `expected` and is in `frame_id`."""
    checked = 0
    for stamp in stamps:
        msg = collector.get(stamp)
        if msg is None:
            failures.append("%s: no scan for the message stamped %s" % (name, stamp))
            continue
        problem = same_ranges(list(msg.ranges), expected)
        if problem:
            failures.append("%s scan at %s: %s" % (name, stamp, problem))
        if msg.header.frame_id != frame_id:
            failures.append("%s scan frame_id '%s', expected '%s'" % (name, msg.header.frame_id, frame_id))
        checked += 1
    hits = sum(1 for r in expected if hits_range[0] <= r < hits_range[1])
    if hits < min_hits:
        failures.append("%s: the reference scan has only %d hits: the comparison would prove little" % (name, hits))
    print("%s: %d scans checked against the library's (%d beams, %d hits), frame '%s'"
          % (name, checked, len(expected), hits, frame_id))
    return checked


def check_stats(name, collector, expected, failures, count_range):
    """Between count_range[0] and count_range[1] stats messages arrived (the
    node's ~diagnostics_period), each equal to the library's numbers (every
    frame in the bag is the same one)."""
    lines = collector.stats()
    if not count_range[0] <= len(lines) <= count_range[1]:
        failures.append("%s: %d messages on its stats topic, expected %d to %d"
                        % (name, len(lines), count_range[0], count_range[1]))
    for line in lines:
        got = {k: v for k, v in line.items() if k not in ("stamp", "latency_ms")}
        if got != expected:
            failures.append("%s stats at %s: %r, expected %r" % (name, line.get("stamp"), got, expected))
            return
        latency = line.get("latency_ms")
        if latency is None or not 0.0 <= latency < 10000.0:
            failures.append("%s stats at %s: latency_ms %r, expected a time in ms" % (name, line.get("stamp"), latency))
            return
    print("%s: %d stats messages, each equal to the library's (%s); latency_ms %s"
          % (name, len(lines), " ".join("%s=%d" % kv for kv in sorted(expected.items())),
             " ".join("%.3f" % line["latency_ms"] for line in lines[:5]) + (" ..." if len(lines) > 5 else "")))


FOOTPRINT_FRAME = "velodyne_footprint"


class FootprintCollector:
    """The node's base_link -> velodyne_footprint transforms on /tf, by stamp."""

    def __init__(self):
        from tf2_msgs.msg import TFMessage
        self.lock = threading.Lock()
        self.by_stamp = {}
        self.subscriber = rospy.Subscriber("/tf", TFMessage, self.on_message, queue_size=100)

    def on_message(self, msg):
        with self.lock:
            for t in msg.transforms:
                if t.child_frame_id == FOOTPRINT_FRAME:
                    self.by_stamp[t.header.stamp.to_nsec()] = t

    def check(self, stamps, failures):
        """One transform per scan, at the sensor's x, y in base_link, z 0, no turn."""
        with self.lock:
            found = [self.by_stamp.get(s.to_nsec()) for s in stamps]
        for stamp, t in zip(stamps, found):
            if t is None:
                failures.append("tf: no %s transform on /tf at %s" % (FOOTPRINT_FRAME, stamp))
                continue
            v, q = t.transform.translation, t.transform.rotation
            if t.header.frame_id != "base_link" or abs(v.x - TF_TRANSLATION[0]) > 1e-9 or \
                    abs(v.y - TF_TRANSLATION[1]) > 1e-9 or v.z != 0.0 or (q.x, q.y, q.z, q.w) != (0.0, 0.0, 0.0, 1.0):
                failures.append("tf: %s at %s is %s -> (%r, %r, %r), rotation (%r, %r, %r, %r); expected base_link -> "
                                "(%r, %r, 0), no rotation" % (FOOTPRINT_FRAME, stamp, t.header.frame_id, v.x, v.y, v.z,
                                                              q.x, q.y, q.z, q.w, TF_TRANSLATION[0], TF_TRANSLATION[1]))
                return
        print("tf: %d %s transforms on /tf, base_link -> (%.3f, %.3f, 0)"
              % (sum(t is not None for t in found), FOOTPRINT_FRAME, TF_TRANSLATION[0], TF_TRANSLATION[1]))


def static_transform():
    from tf2_msgs.msg import TFMessage
    t = TransformStamped()
    t.header.stamp = rospy.Time(0)
    t.header.frame_id = "base_link"
    t.child_frame_id = "velodyne"
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = TF_TRANSLATION
    q = quaternion(TF_ROLL, TF_PITCH, TF_YAW)
    t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w = q
    return TFMessage(transforms=[t]), q


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--reference", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--bag", required=True, help="where to write the bag")
    parser.add_argument("--tf", action="store_true", help="also the tf part (a pff_node with ~target_frame base_link)")
    parser.add_argument("--frames", type=int, default=20)
    args = parser.parse_args()
    failures = []
    pcd = args.data + "/vlp16_indoor_room.pcd"
    angles = [repr(math.pi), repr(math.radians(0.4)), "0.05", "30"]
    expected, expected_stats = reference([args.reference, "cloud", pcd, "0.40", "0.05", "0.40"] + angles)
    expected_depth, expected_depth_stats = reference([args.reference, "depth",
                                                      args.data + "/kinect_grabber_depth_mm.pgm", "525", "525",
                                                      "320", "240", "0.6", "0.45", "10"])
    tf_message, q = static_transform()
    if args.tf:
        expected_tf, _ = reference([args.reference, "cloud_tf", pcd] + [repr(v) for v in TF_TRANSLATION]
                                   + [repr(v) for v in q] + ["0.05", "0.40"] + angles)
        if same_ranges(expected_tf, expected) is None:
            failures.append("tf: the transform's scan equals the plain one: the tf check would prove little")

    # --- The bag.
    cloud = read_pcd(pcd)
    image, info = depth_messages(args.data)
    clock = rospy.Time(100)
    step = rospy.Duration(0, 50000000)
    cloud_stamps, depth_stamps, tf_stamps = [], [], []
    with rosbag.Bag(args.bag, "w") as bag:
        for i in range(args.frames):
            cloud.header.stamp = rospy.Time(1000, i * 50000000)
            bag.write("/points", cloud, t=clock)
            cloud_stamps.append(cloud.header.stamp)
            clock += step
        broken = read_pcd(pcd)
        broken.data = broken.data[:-1]
        broken.header.stamp = rospy.Time(2000, 0)
        bag.write("/points", broken, t=clock + step * 2)
        cloud.header.stamp = rospy.Time(2001, 0)
        bag.write("/points", cloud, t=clock + step * 6)
        cloud_stamps.append(cloud.header.stamp)
        clock += step * 8
        for i in range(max(5, args.frames // 2)):
            stamp = rospy.Time(3000, i * 50000000)
            info.header.stamp = image.header.stamp = stamp
            bag.write("/camera/depth/camera_info", info, t=clock)
            bag.write("/camera/depth/image_raw", image, t=clock + rospy.Duration(0, 20000000))
            depth_stamps.append(stamp)
            clock += step
        if args.tf:
            for i in range(max(5, args.frames // 2)):
                cloud.header.stamp = rospy.Time(6000, i * 50000000)
                bag.write("/tf_points", cloud, t=clock)
                tf_stamps.append(cloud.header.stamp)
                clock += step
            lost = read_pcd(pcd)
            lost.header.frame_id = UNKNOWN_FRAME
            lost.header.stamp = rospy.Time(7000, 0)
            bag.write("/tf_points", lost, t=clock + step * 2)
            cloud.header.stamp = rospy.Time(7001, 0)
            bag.write("/tf_points", cloud, t=clock + step * 6)
            tf_stamps.append(cloud.header.stamp)

    rospy.init_node("travkit_scan_bag_test", anonymous=True, disable_signals=True)
    scans = Collector("/scan", LaserScan)
    cloud_stats = Collector("/pff_node/stats", String)
    depth_scans = Collector("/depth_scan", LaserScan)
    depth_stats = Collector("/depth_pff_node/stats", String)
    waited = [scans.subscriber, cloud_stats.subscriber, depth_scans.subscriber, depth_stats.subscriber]
    if args.tf:
        from tf2_msgs.msg import TFMessage
        tf_scans = Collector("/tf_scan", LaserScan)
        footprints = FootprintCollector()
        tf_pub = rospy.Publisher("/tf_static", TFMessage, queue_size=1, latch=True)
        tf_pub.publish(tf_message)
        waited += [tf_scans.subscriber, tf_pub]  # tf_pub: the tf node's listener
    if not wait_connected(waited):
        print("FAIL: the nodes' topics did not connect within 20 s")
        return 1

    # -d 2: after advertising, give the nodes time to connect before the
    # first message, or the first ones would be lost.
    start = time.monotonic()
    subprocess.run(["rosbag", "play", "-q", "-d", "2", args.bag], check=True, stdout=subprocess.DEVNULL, timeout=60)
    # The very first image may beat its CameraInfo to the node: it is then
    # dropped with a warning, so only the later ones must all arrive.
    everything = [(scans, cloud_stamps), (depth_scans, depth_stamps[1:])] + ([(tf_scans, tf_stamps)] if args.tf else [])
    for collector, stamps in everything:
        collector.wait_for(stamps, 10.0)
    time.sleep(0.5)  # late stats messages, for the upper bounds
    print("bag of %d clouds, %d depth images%s played in %.1f s"
          % (len(cloud_stamps) + 1, len(depth_stamps), ", %d tf clouds" % (len(tf_stamps) + 1) if args.tf else "",
             time.monotonic() - start))

    # --- PointCloud2 -> pff_node, the VLP-16 frame; the malformed cloud
    # gets no scan, the one after it does.
    check_scans("cloud", scans, cloud_stamps, expected, "base_scan", failures, (0.05, 30.0), 300)
    for stamp in cloud_stamps:
        msg = scans.get(stamp)
        if msg is not None and (abs(msg.angle_min + math.pi) > 1e-6 or abs(msg.angle_increment - math.radians(0.4)) > 1e-7):
            failures.append("cloud scan angles %r, %r" % (msg.angle_min, msg.angle_increment))
            break
    if scans.get(rospy.Time(2000, 0)) is not None:
        failures.append("a scan was published for a malformed cloud")
    else:
        print("malformed cloud: no scan, and the next cloud got its scan")
    # pff_node runs with ~diagnostics_period 0: one stats message per good cloud.
    check_stats("cloud", cloud_stats, expected_stats, failures, (len(cloud_stamps), len(cloud_stamps)))

    # --- depth Image + CameraInfo -> depth_pff_node.
    check_scans("depth", depth_scans, depth_stamps[1:], expected_depth, "camera_depth_frame", failures, (0.45, 10.0), 100)
    # depth_pff_node keeps the default 1 s: the images came within about
    # 0.5 s, so one message, two if a scheduling delay stretched that.
    check_stats("depth", depth_stats, expected_depth_stats, failures, (1, 2))

    # --- pff_node with ~target_frame base_link: the scan of the pose tf
    # gives, in base_link; nothing for the cloud from an unknown frame.
    if args.tf:
        # The sensor is 0.12 m, -0.05 m off base_link: the scans are in the
        # frame of the floor under it, which the node broadcasts on tf.
        check_scans("tf", tf_scans, tf_stamps, expected_tf, FOOTPRINT_FRAME, failures, (0.05, 30.0), 300)
        footprints.check(tf_stamps, failures)
        if tf_scans.get(rospy.Time(7000, 0)) is not None:
            failures.append("tf: a scan was published for a cloud whose frame tf does not know")
        else:
            print("tf: no scan for the cloud from '%s', and the next cloud got its scan" % UNKNOWN_FRAME)

    for failure in failures:
        print("FAIL: " + failure)
    rospy.signal_shutdown("done")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
