#!/usr/bin/python3
"""Publishes the bundled frames to pff_node and depth_pff_node
through a running roscore and checks every scan they publish against the
library's own result for the same frame (travkit_ros_scan_reference), float
for float, and every ~stats line against the library's FrameStats. Run by roscore_test.sh, which starts the master and the nodes.

Exit status: 0 when every check passed, 1 otherwise (each failure printed)."""
import argparse
import math
import struct
import subprocess
import sys
import threading
import time

import rospy
from sensor_msgs.msg import CameraInfo, Image, LaserScan, PointCloud2, PointField
from std_msgs.msg import String

PCD_TYPES = {("F", 4): PointField.FLOAT32, ("F", 8): PointField.FLOAT64, ("U", 1): PointField.UINT8,
             ("I", 1): PointField.INT8, ("U", 2): PointField.UINT16, ("I", 2): PointField.INT16,
             ("U", 4): PointField.UINT32, ("I", 4): PointField.INT32}


def read_pcd(path):
    """A binary PCD file as a PointCloud2 message whose data are the file's bytes."""
    with open(path, "rb") as f:
        blob = f.read()
    header, offset = {}, 0
    while True:
        end = blob.index(b"\n", offset)
        line = blob[offset:end].decode("ascii").strip()
        offset = end + 1
        if not line or line.startswith("#"):
            continue
        key, *values = line.split()
        header[key] = values
        if key == "DATA":
            break
    if header["DATA"][0] != "binary":
        raise ValueError("%s: DATA %s, expected binary" % (path, header["DATA"][0]))
    msg = PointCloud2()
    position = 0
    for name, size, kind, count in zip(header["FIELDS"], header["SIZE"], header["TYPE"], header["COUNT"]):
        msg.fields.append(PointField(name=name, offset=position, datatype=PCD_TYPES[(kind, int(size))],
                                     count=int(count)))
        position += int(size) * int(count)
    msg.width, msg.height = int(header["WIDTH"][0]), int(header["HEIGHT"][0])
    msg.point_step = position
    msg.row_step = position * msg.width
    msg.is_bigendian = False
    msg.is_dense = False
    msg.data = blob[offset:offset + msg.row_step * msg.height]
    msg.header.frame_id = "velodyne"
    return msg


def read_pgm(path):
    """A 16-bit binary PGM: width, height and its big-endian sample bytes."""
    with open(path, "rb") as f:
        blob = f.read()
    fields, offset = [], 0
    while len(fields) < 4:
        while blob[offset:offset + 1].isspace():
            offset += 1
        end = offset
        while not blob[end:end + 1].isspace():
            end += 1
        fields.append(blob[offset:end])
        offset = end
    offset += 1  # the single whitespace after maxval
    if fields[0] != b"P5" or int(fields[3]) <= 255:
        raise ValueError("%s: not a 16-bit binary PGM" % path)
    width, height = int(fields[1]), int(fields[2])
    return width, height, blob[offset:offset + 2 * width * height]


def reference(command):
    """The reference program's ranges and its `stats` line as a dict."""
    text = subprocess.run(command, check=True, stdout=subprocess.PIPE, universal_newlines=True).stdout
    ranges, stats = [], None
    for line in text.splitlines():
        if line.startswith("stats "):
            stats = parse_stats(line[len("stats "):])
        else:
            ranges.append(float(line))
    if stats is None:
        raise RuntimeError("%s printed no stats line" % command[0])
    return ranges, stats


def parse_stats(line):
    """`key=value key=value ...` (a node's ~stats message) as a dict of ints,
    except the stamp, kept as text."""
    fields = dict(pair.split("=", 1) for pair in line.split())
    return {k: (v if k == "stamp" else int(v)) for k, v in fields.items()}


class StatsCollector:
    """The ~stats lines of one node, parsed."""

    def __init__(self, topic):
        self.lock = threading.Lock()
        self.lines = []
        self.subscriber = rospy.Subscriber(topic, String, self.on_stats, queue_size=100)

    def on_stats(self, msg):
        with self.lock:
            self.lines.append(parse_stats(msg.data))

    def received(self):
        with self.lock:
            return list(self.lines)


def wait_stats_connected(collector, timeout_s=20.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if collector.subscriber.get_num_connections() > 0:
            return True
        time.sleep(0.05)
    return False


def check_stats(name, collector, expected, failures, count_range, timeout_s=10.0):
    """Between count_range[0] and count_range[1] stats messages arrived (the
    node's ~diagnostics_period), and each equals the library's numbers for
    the frame (every frame published is the same one)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline and len(collector.received()) < count_range[0]:
        time.sleep(0.05)
    time.sleep(0.3)  # any late extra message, for the upper bound
    lines = collector.received()
    if not count_range[0] <= len(lines) <= count_range[1]:
        failures.append("%s: %d messages on its stats topic, expected %d to %d"
                        % (name, len(lines), count_range[0], count_range[1]))
        if not lines:
            return
    for line in lines:
        got = {k: v for k, v in line.items() if k != "stamp"}
        if got != expected:
            failures.append("%s stats at %s: %r, expected %r" % (name, line.get("stamp"), got, expected))
            return
    print("%s: %d stats messages, each equal to the library's (%s)"
          % (name, len(lines), " ".join("%s=%d" % kv for kv in sorted(expected.items()))))


def as_float32(values):
    return list(struct.unpack("%df" % len(values), struct.pack("%df" % len(values), *values)))


def same_ranges(got, expected):
    """Float for float: both are float32; NaN equals NaN."""
    if len(got) != len(expected):
        return "%d ranges, expected %d" % (len(got), len(expected))
    for i, (a, b) in enumerate(zip(as_float32(got), as_float32(expected))):
        if not (a == b or (math.isnan(a) and math.isnan(b))):
            return "beam %d: %r, expected %r" % (i, a, b)
    return None


class Collector:
    """Scans by stamp, with the wall time each arrived."""

    def __init__(self, topic):
        self.lock = threading.Lock()
        self.scans = {}
        self.subscriber = rospy.Subscriber(topic, LaserScan, self.on_scan, queue_size=200)

    def on_scan(self, msg):
        with self.lock:
            self.scans[msg.header.stamp.to_nsec()] = (time.monotonic(), msg)

    def wait_for(self, stamps, timeout_s):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline and not rospy.is_shutdown():
            with self.lock:
                if all(s.to_nsec() in self.scans for s in stamps):
                    return True
            time.sleep(0.01)
        return False

    def get(self, stamp):
        with self.lock:
            return self.scans.get(stamp.to_nsec())


def wait_connected(publisher, collector, timeout_s=20.0):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if publisher.get_num_connections() > 0 and collector.subscriber.get_num_connections() > 0:
            return True
        time.sleep(0.05)
    return False


def sweep(name, publisher, message, collector, epoch, seconds=2.0):
    """Publishes `message` for `seconds` at each rate and prints the scans
    received / sent and their latency. The node keeps the CameraInfo it has,
    so a depth image needs no new one. The publisher is rospy: at high rates
    it, not the node, may be the limit (the achieved rate is printed)."""
    for rate in (10, 30, 60, 120, 240, 500, 1000):
        sent = {}
        count = int(rate * seconds)
        start = time.monotonic()
        for i in range(count):
            message.header.stamp = rospy.Time(epoch + rate, i * 1000)
            sent[message.header.stamp.to_nsec()] = time.monotonic()
            publisher.publish(message)
            delay = start + (i + 1) / rate - time.monotonic()
            if delay > 0:
                time.sleep(delay)
        achieved = count / (time.monotonic() - start)
        time.sleep(0.5)
        with collector.lock:
            latencies = sorted(1000.0 * (collector.scans[k][0] - t) for k, t in sent.items() if k in collector.scans)
        median = latencies[len(latencies) // 2] if latencies else float("nan")
        print("sweep %s: asked %d Hz, published %.0f Hz, %d of %d scans received (%.0f%%), latency median %.2f ms"
              % (name, rate, achieved, len(latencies), count, 100.0 * len(latencies) / count, median))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--reference", required=True)
    parser.add_argument("--data", required=True)
    parser.add_argument("--frames", type=int, default=20)
    parser.add_argument("--sweep", action="store_true",
                        help="afterwards, publish each frame at increasing rates and report the share of scans received")
    args = parser.parse_args()
    failures = []
    rospy.init_node("travkit_roscore_test", anonymous=True, disable_signals=True)

    # --- PointCloud2 -> pff_node, the VLP-16 frame.
    cloud = read_pcd(args.data + "/vlp16_indoor_room.pcd")
    expected, expected_stats = reference([args.reference, "cloud", args.data + "/vlp16_indoor_room.pcd",
                                          "0.40", "0.05", "0.40",
                                          repr(math.pi), repr(math.radians(0.4)), "0.05", "30"])
    cloud_pub = rospy.Publisher("/points", PointCloud2, queue_size=10)
    scans = Collector("/scan")
    cloud_stats = StatsCollector("/pff_node/stats")
    if not wait_connected(cloud_pub, scans) or not wait_stats_connected(cloud_stats):
        print("FAIL: pff_node did not connect to /points and /scan within 20 s")
        return 1
    stamps, sent = [], {}
    for i in range(args.frames):
        cloud.header.stamp = rospy.Time(1000, i * 50000000)
        sent[cloud.header.stamp.to_nsec()] = time.monotonic()
        cloud_pub.publish(cloud)
        stamps.append(cloud.header.stamp)
        time.sleep(0.05)
    if not scans.wait_for(stamps, 15.0):
        with scans.lock:
            got = len(scans.scans)
        failures.append("cloud: %d of %d scans arrived" % (got, len(stamps)))
    latencies = []
    for stamp in stamps:
        entry = scans.get(stamp)
        if entry is None:
            continue
        arrived, msg = entry
        latencies.append(1000.0 * (arrived - sent[stamp.to_nsec()]))
        problem = same_ranges(list(msg.ranges), expected)
        if problem:
            failures.append("cloud scan at %s: %s" % (stamp, problem))
        if msg.header.frame_id != "base_scan":
            failures.append("cloud scan frame_id '%s', expected base_scan" % msg.header.frame_id)
        if abs(msg.angle_min + math.pi) > 1e-6 or abs(msg.angle_increment - math.radians(0.4)) > 1e-7:
            failures.append("cloud scan angles %r, %r" % (msg.angle_min, msg.angle_increment))
    hits = sum(1 for r in expected if 0.05 <= r < 30.0)
    if hits < 300:
        failures.append("the reference scan has only %d hits: the comparison would prove little" % hits)
    if latencies:
        latencies.sort()
        print("cloud: %d scans identical to the library's (%d beams, %d hits); latency publish -> scan received: "
              "median %.2f ms, max %.2f ms" % (len(latencies), len(expected), hits, latencies[len(latencies) // 2],
                                              latencies[-1]))

    # pff_node runs with ~diagnostics_period 0: one stats message a frame.
    check_stats("cloud", cloud_stats, expected_stats, failures, (len(stamps), len(stamps)))

    # --- A malformed cloud is dropped with an error; the next one still gets its scan.
    broken = read_pcd(args.data + "/vlp16_indoor_room.pcd")
    broken.data = broken.data[:-1]
    broken.header.stamp = rospy.Time(2000, 0)
    cloud_pub.publish(broken)
    time.sleep(0.2)
    cloud.header.stamp = rospy.Time(2001, 0)
    cloud_pub.publish(cloud)
    if not scans.wait_for([cloud.header.stamp], 10.0):
        failures.append("no scan for the valid cloud after a malformed one: did the node stop?")
    if scans.get(rospy.Time(2000, 0)) is not None:
        failures.append("a scan was published for a malformed cloud")
    else:
        print("malformed cloud: dropped, and the next cloud got its scan")

    # --- depth Image + CameraInfo -> depth_pff_node, the Kinect frame,
    # published big-endian with 6 bytes of row padding.
    width, height, pixels = read_pgm(args.data + "/kinect_grabber_depth_mm.pgm")
    padding = 6
    image = Image(height=height, width=width, encoding="16UC1", is_bigendian=1, step=2 * width + padding)
    rows = [pixels[2 * width * v:2 * width * (v + 1)] + b"\0" * padding for v in range(height)]
    image.data = b"".join(rows)
    info = CameraInfo(height=height, width=width, distortion_model="plumb_bob")
    info.K = [525.0, 0.0, 320.0, 0.0, 525.0, 240.0, 0.0, 0.0, 1.0]
    expected_depth, expected_depth_stats = reference([args.reference, "depth",
                                                      args.data + "/kinect_grabber_depth_mm.pgm", "525", "525",
                                                      "320", "240", "0.6", "0.45", "10"])
    image_pub = rospy.Publisher("/camera/depth/image_raw", Image, queue_size=10)
    info_pub = rospy.Publisher("/camera/depth/camera_info", CameraInfo, queue_size=10)
    depth_scans = Collector("/depth_scan")
    depth_stats = StatsCollector("/depth_pff_node/stats")
    if (not wait_connected(image_pub, depth_scans) or not wait_connected(info_pub, depth_scans)
            or not wait_stats_connected(depth_stats)):
        print("FAIL: depth_pff_node did not connect within 20 s")
        return 1
    depth_stamps, depth_sent = [], {}
    for i in range(max(5, args.frames // 2)):
        stamp = rospy.Time(3000, i * 50000000)
        info.header.stamp = image.header.stamp = stamp
        info_pub.publish(info)
        time.sleep(0.02)  # the CameraInfo first, as a camera driver sends it
        depth_sent[stamp.to_nsec()] = time.monotonic()
        image_pub.publish(image)
        depth_stamps.append(stamp)
        time.sleep(0.05)
    # The very first image may beat its CameraInfo to the node: it is then
    # dropped with a warning, so only the later ones must all arrive.
    if not depth_scans.wait_for(depth_stamps[1:], 15.0):
        failures.append("depth: not every scan arrived")
    depth_latencies = []
    for stamp in depth_stamps:
        entry = depth_scans.get(stamp)
        if entry is None:
            continue
        arrived, msg = entry
        depth_latencies.append(1000.0 * (arrived - depth_sent[stamp.to_nsec()]))
        problem = same_ranges(list(msg.ranges), expected_depth)
        if problem:
            failures.append("depth scan at %s: %s" % (stamp, problem))
        if msg.header.frame_id != "camera_depth_frame":
            failures.append("depth scan frame_id '%s'" % msg.header.frame_id)
    depth_hits = sum(1 for r in expected_depth if 0.45 <= r < 10.0)
    if depth_hits < 100:
        failures.append("the reference depth scan has only %d hits" % depth_hits)
    if depth_latencies:
        depth_latencies.sort()
        print("depth: %d scans identical to the library's (%d beams, %d hits); latency publish -> scan received: "
              "median %.2f ms, max %.2f ms" % (len(depth_latencies), len(expected_depth), depth_hits,
                                              depth_latencies[len(depth_latencies) // 2], depth_latencies[-1]))

    # depth_pff_node keeps the default 1 s: the images came within about
    # 0.7 s, so one message, two if a scheduling delay stretched that.
    check_stats("depth", depth_stats, expected_depth_stats, failures, (1, 2))

    if args.sweep:
        sweep("cloud", cloud_pub, cloud, scans, 4000)
        sweep("depth", image_pub, image, depth_scans, 5000)

    for failure in failures:
        print("FAIL: " + failure)
    rospy.signal_shutdown("done")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
