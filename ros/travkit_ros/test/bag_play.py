"""Waiting for topics to connect and playing a bag into the nodes under
test: shared by the roscore test's comparison scripts. Run with
/usr/bin/python3 (Debian's rospy and rosbag)."""
import subprocess
import time


def wait_connected(items, timeout_s=20.0):
    """True once every subscriber or publisher in `items` has a connection."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if all(i.get_num_connections() > 0 for i in items):
            return True
        time.sleep(0.05)
    return False


def play_bag(bag, rate=1.0, done=lambda: True, wait_s=10.0, timeout_s=120):
    """Plays `bag` with rosbag, then waits up to `wait_s` for done() and half
    a second more, so that a surplus message would arrive and be counted.
    Returns the seconds it took. -d 2: after advertising, rosbag gives the
    nodes time to connect before the first message, or it would be lost."""
    start = time.monotonic()
    subprocess.run(["rosbag", "play", "-q", "-d", "2", "-r", repr(rate), bag], check=True,
                   stdout=subprocess.DEVNULL, timeout=timeout_s)
    deadline = time.monotonic() + wait_s
    while time.monotonic() < deadline and not done():
        time.sleep(0.05)
    time.sleep(0.5)
    return time.monotonic() - start
