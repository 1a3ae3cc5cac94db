"""The bundled frames as ROS messages and the library's scans of them:
shared by scan_bag_and_compare.py (the roscore test) and latency_sweep.py.
Run with /usr/bin/python3 (Debian's rospy and rosbag)."""
import math
import struct
import subprocess

from sensor_msgs.msg import CameraInfo, Image, PointCloud2, PointField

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
    except the stamp, kept as text, and latency_ms, a float."""
    fields = dict(pair.split("=", 1) for pair in line.split())
    return {k: (v if k == "stamp" else float(v) if k == "latency_ms" else int(v)) for k, v in fields.items()}


def as_float32(values):
    return list(struct.unpack("%df" % len(values), struct.pack("%df" % len(values), *values)))


def same_ranges(got, expected):
    """Float for float: both are float32; NaN equals NaN. None when equal,
    else the first difference."""
    if len(got) != len(expected):
        return "%d ranges, expected %d" % (len(got), len(expected))
    for i, (a, b) in enumerate(zip(as_float32(got), as_float32(expected))):
        if not (a == b or (math.isnan(a) and math.isnan(b))):
            return "beam %d: %r, expected %r" % (i, a, b)
    return None


def depth_messages(data_dir, padding=6):
    """The Kinect frame as a big-endian 16UC1 Image with `padding` bytes at
    the end of each row, and its CameraInfo (fx = fy = 525, cx = 320, cy = 240)."""
    width, height, pixels = read_pgm(data_dir + "/kinect_grabber_depth_mm.pgm")
    image = Image(height=height, width=width, encoding="16UC1", is_bigendian=1, step=2 * width + padding)
    rows = [pixels[2 * width * v:2 * width * (v + 1)] + b"\0" * padding for v in range(height)]
    image.data = b"".join(rows)
    info = CameraInfo(height=height, width=width, distortion_model="plumb_bob")
    info.K = [525.0, 0.0, 320.0, 0.0, 525.0, 240.0, 0.0, 0.0, 1.0]
    return image, info
