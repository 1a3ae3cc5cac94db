#!/usr/bin/python3
"""Latency and throughput of pff_node (the bundled VLP-16 frame) and
depth_pff_node (the bundled 640 x 480 Kinect depth frame): a bag of N
copies of the frame, each with its own stamp, 10 ms apart in bag time, is
played with `rosbag play -r` at each rate asked for, into a node started
afresh for each rate on a roscore of this script's own (a free loopback
port). Prints a Markdown table. Run by hand, not by ctest:

  /usr/bin/python3 ros/travkit_ros/test/latency_sweep.py --nodes build/ros/travkit_ros --data tests/data

Per rate it reports the copies played, the clouds (images) the node
filtered and the scans that came back (the node's subscriber queue,
~queue_size = 2, drops the oldest message when the node falls behind), and
the node's added latency per message: `latency_ms` of its ~stats line
(~diagnostics_period 0: one line per frame), the time from roscpp's receipt
of the message (before it waits in the subscriber queue) to the scan's
publication; the transport to and from the node is not in it. The node's
mean processing time (callback to publish, from its shutdown line) is
reported beside it.

Needs Debian's roscore, rospy, rosbag (python3-rosbag) and /usr/bin/python3."""
import argparse
import os
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time

BAG_STEP_NS = 10000000  # 10 ms between copies in bag time: -r rate/100 plays `rate` Hz


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def start(command, log_path, env):
    """A process in a session of its own (so it and its children can be
    ended by its id), stdout and stderr to log_path."""
    log = open(log_path, "w")
    return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)


def stop(process, timeout_s=10.0):
    if process.poll() is not None:
        return
    os.killpg(process.pid, signal.SIGINT)
    try:
        process.wait(timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)
        process.wait()


def write_bag(path, case, copies, data_dir):
    import rosbag
    import rospy
    from scan_messages import depth_messages, read_pcd
    t0 = rospy.Time(100)
    with rosbag.Bag(path, "w") as bag:
        if case == "cloud":
            message = read_pcd(data_dir + "/vlp16_indoor_room.pcd")
        else:
            message, info = depth_messages(data_dir)
        for i in range(copies):
            t = t0 + rospy.Duration(0, i * BAG_STEP_NS)
            message.header.stamp = rospy.Time(1000) + rospy.Duration(0, i * BAG_STEP_NS)
            if case == "cloud":
                bag.write("/points", message, t=t)
            else:
                info.header.stamp = message.header.stamp
                bag.write("/camera/depth/camera_info", info, t=t - rospy.Duration(0, 1000000))
                bag.write("/camera/depth/image_raw", message, t=t)


class Scans:
    """The stamps of the scans that came back, and the latency_ms of each
    frame's ~stats line."""

    def __init__(self, scan_topic, stats_topic):
        import rospy
        from sensor_msgs.msg import LaserScan
        from std_msgs.msg import String
        self.lock = threading.Lock()
        self.stamps, self.latencies, self.first, self.last = set(), [], None, None
        self.scan_sub = rospy.Subscriber(scan_topic, LaserScan, self.on_scan, queue_size=10000)
        self.stats_sub = rospy.Subscriber(stats_topic, String, self.on_stats, queue_size=10000)

    def on_scan(self, msg):
        now = time.monotonic()
        with self.lock:
            self.stamps.add(msg.header.stamp.to_nsec())
            self.first = now if self.first is None else self.first
            self.last = now

    def on_stats(self, msg):
        from scan_messages import parse_stats
        latency = parse_stats(msg.data)["latency_ms"]
        with self.lock:
            self.latencies.append(latency)

    def reset(self):
        with self.lock:
            self.stamps, self.latencies, self.first, self.last = set(), [], None, None


NODES = {
    "cloud": ("pff_node", ["cloud_in:=/points", "scan:=/scan", "_angle_min:=-3.141592653589793",
                           "_angle_max:=3.141592653589793", "_angle_increment:=0.006981317007977318",
                           "_min_height:=0.05", "_max_height:=0.40", "_range_min:=0.05", "_range_max:=30.0",
                           "_sensor_height:=0.40", "_diagnostics_period:=0.0"]),
    "depth": ("depth_pff_node", ["image:=/camera/depth/image_raw", "scan:=/scan", "_sensor_height:=0.6",
                                 "_range_min:=0.45", "_range_max:=10.0", "_diagnostics_period:=0.0"]),
}


def node_processing(log_path):
    """The node's shutdown line: 'N clouds, D dropped, processing M ms mean, X ms max'."""
    with open(log_path) as f:
        for line in f:
            if "processing" in line and "mean" in line:
                words = line.replace(",", " ").split()
                frames = int(words[1])
                mean = float(words[words.index("processing") + 1])
                return frames, mean
    return None, None


def sweep(case, rates, copies, args, env, scratch):
    bag = os.path.join(scratch, case + ".bag")
    write_bag(bag, case, copies, args.data)
    name = NODES[case][0]
    scans = Scans("/scan", "/%s/stats" % name)
    rows = []
    for rate in rates:
        scans.reset()
        params = NODES[case][1]
        log_path = os.path.join(scratch, "%s_%d.log" % (name, rate))
        node = start([os.path.join(args.nodes, name), "__name:=" + name] + params, log_path, env)
        deadline = time.monotonic() + 20.0
        while (scans.scan_sub.get_num_connections() == 0 or scans.stats_sub.get_num_connections() == 0) \
                and time.monotonic() < deadline:
            time.sleep(0.05)
        subprocess.run(["rosbag", "play", "-q", "-d", "2", "-r", repr(rate * BAG_STEP_NS / 1e9), bag], check=True,
                       stdout=subprocess.DEVNULL, env=env, timeout=60 + 2 * copies / rate)
        time.sleep(1.0)  # the last scans
        stop(node)
        frames, processing_ms = node_processing(log_path)
        with scans.lock:
            received, latencies = len(scans.stamps), sorted(scans.latencies)
            span = scans.last - scans.first if received > 1 else 0.0
        row = {"case": case, "rate": rate, "copies": copies, "filtered": frames, "scans": received,
               "out_rate": (received - 1) / span if span > 0 else float("nan"),
               "median": statistics.median(latencies) if latencies else float("nan"),
               "p90": latencies[int(0.9 * (len(latencies) - 1))] if latencies else float("nan"),
               "max": latencies[-1] if latencies else float("nan"), "processing": processing_ms}
        rows.append(row)
        print("%s at %d Hz: %d of %d scans (%.0f scans/s), latency median %.2f ms, p90 %.2f ms; node filtered %s, %.3f ms mean"
              % (case, rate, row["scans"], copies, row["out_rate"], row["median"], row["p90"], frames if frames is not None else -1,
                 processing_ms if processing_ms is not None else float("nan")), file=sys.stderr)
    os.remove(bag)
    scans.scan_sub.unregister()
    scans.stats_sub.unregister()
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--nodes", required=True, help="the directory holding pff_node and depth_pff_node")
    parser.add_argument("--data", required=True, help="tests/data")
    parser.add_argument("--cases", default="cloud,depth", help="cloud (pff_node), depth (depth_pff_node)")
    parser.add_argument("--rates", default="10,20,50,100,200,500", help="Hz, comma-separated")
    parser.add_argument("--copies", type=int, default=200, help="copies of the frame in the bag")
    args = parser.parse_args()
    rates = [int(r) for r in args.rates.split(",")]
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

    scratch = tempfile.mkdtemp(prefix="travkit_latency_")
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_IP="127.0.0.1",
               ROS_HOME=os.path.join(scratch, "ros_home"), ROS_LOG_DIR=os.path.join(scratch, "log"))
    env.pop("ROS_HOSTNAME", None)
    env.pop("ROS_NAMESPACE", None)
    os.environ.update({k: env[k] for k in ("ROS_MASTER_URI", "ROS_IP", "ROS_HOME", "ROS_LOG_DIR")})
    os.environ.pop("ROS_HOSTNAME", None)
    roscore = start(["roscore", "-p", str(port)], os.path.join(scratch, "roscore.log"), env)
    try:
        import rosgraph
        deadline = time.monotonic() + 20.0
        while not rosgraph.is_master_online() and time.monotonic() < deadline:
            time.sleep(0.1)
        if not rosgraph.is_master_online():
            print("latency_sweep: roscore did not come up on port %d" % port, file=sys.stderr)
            return 1
        import rospy
        rospy.init_node("travkit_latency_sweep", anonymous=True, disable_signals=True)
        rows = []
        for case in args.cases.split(","):
            rows += sweep(case, rates, args.copies, args, env, scratch)
        rospy.signal_shutdown("done")
    finally:
        stop(roscore)
        subprocess.run(["rm", "-rf", scratch], check=False)

    frames = {"cloud": "VLP-16, 14,831 points -> 900 beams", "depth": "640 x 480 depth -> 641 beams"}
    print("| node, frame | played at [Hz] | scans / copies played | scans/s, first to last | filtered by the node "
          "| latency median [ms] | p90 [ms] | max [ms] | node processing, mean [ms] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %d | %d / %d (%.0f %%) | %.0f | %s | %.2f | %.2f | %.2f | %s |"
              % ("pff_node, " + frames["cloud"] if r["case"] == "cloud" else "depth_pff_node, " + frames["depth"],
                 r["rate"], r["scans"], r["copies"], 100.0 * r["scans"] / r["copies"], r["out_rate"],
                 r["filtered"] if r["filtered"] is not None else "?", r["median"], r["p90"], r["max"],
                 "%.3f" % r["processing"] if r["processing"] is not None else "?"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
