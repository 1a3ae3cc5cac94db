#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets into fuzz/corpus/<target>/.

Seeds are small files cut from the real recordings in tests/data (see
tests/data/README.md for their sources and licences) plus hand-made valid
and edge-case inputs, in the input formats the targets' header comments
describe. The output is deterministic: running this again rewrites the
same bytes. Run from anywhere: python3 fuzz/make_corpus.py
"""
import math
import os
import shutil
import struct
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "tests", "data")
OUT = os.path.join(ROOT, "fuzz", "corpus")


def read(name):
    with open(os.path.join(DATA, name), "rb") as f:
        return f.read()


def write(target, name, data):
    directory = os.path.join(OUT, target)
    os.makedirs(directory, exist_ok=True)
    with open(os.path.join(directory, name), "wb") as f:
        f.write(data)


def f32(*values):
    return struct.pack("<%df" % len(values), *values)


def f64(*values):
    return struct.pack("<%dd" % len(values), *values)


# ---------------------------------------------------------------- PCD files
def split_pcd(data):
    """(header lines, body) of a PCD file."""
    lines, pos = [], 0
    while True:
        end = data.index(b"\n", pos)
        line = data[pos:end].decode()
        lines.append(line)
        pos = end + 1
        if line.startswith("DATA"):
            return lines, data[pos:]


def header_value(lines, key):
    for line in lines:
        if line.split()[:1] == [key]:
            return line.split()[1:]
    return None


def point_step(lines):
    sizes = [int(s) for s in header_value(lines, "SIZE")]
    counts = [int(c) for c in header_value(lines, "COUNT") or ["1"] * len(sizes)]
    return sum(s * c for s, c in zip(sizes, counts))


def make_header(lines, width, height, data):
    out = []
    for line in lines:
        key = line.split()[:1]
        if key == ["WIDTH"]:
            line = "WIDTH %d" % width
        elif key == ["HEIGHT"]:
            line = "HEIGHT %d" % height
        elif key == ["POINTS"]:
            line = "POINTS %d" % (width * height)
        elif key == ["DATA"]:
            line = "DATA " + data
        out.append(line)
    return ("\n".join(out) + "\n").encode()


def lzf_decompress(data, expected):
    out = bytearray()
    i = 0
    while i < len(data):
        ctrl = data[i]
        i += 1
        if ctrl < 32:
            out += data[i:i + ctrl + 1]
            i += ctrl + 1
            continue
        length = ctrl >> 5
        if length == 7:
            length += data[i]
            i += 1
        length += 2
        start = len(out) - ((ctrl & 31) << 8) - data[i] - 1
        i += 1
        for k in range(length):
            out.append(out[start + k])
    assert len(out) == expected
    return bytes(out)


def lzf_compress(data):
    """A small greedy LZF encoder: literal runs and back-references."""
    out, literal, table, i = bytearray(), bytearray(), {}, 0

    def flush():
        for k in range(0, len(literal), 32):
            chunk = literal[k:k + 32]
            out.append(len(chunk) - 1)
            out.extend(chunk)
        literal.clear()

    while i < len(data):
        key = data[i:i + 3]
        j = table.get(key)
        table[key] = i
        if j is not None and len(key) == 3 and i - j - 1 < 8192:
            length = 3
            while i + length < len(data) and length < 264 and data[j + length] == data[i + length]:
                length += 1
            flush()
            distance = i - j - 1
            n = length - 2
            if n < 7:
                out.append((n << 5) | (distance >> 8))
            else:
                out.append((7 << 5) | (distance >> 8))
                out.append(n - 7)
            out.append(distance & 255)
            i += length
        else:
            literal.append(data[i])
            i += 1
    flush()
    return bytes(out)


def to_fields_first(points, sizes):
    """Array of structures -> one block per field (binary_compressed's order)."""
    step = sum(sizes)
    n = len(points) // step
    blocks, offset = [], 0
    for s in sizes:
        blocks.append(b"".join(points[p * step + offset:p * step + offset + s] for p in range(n)))
        offset += s
    return b"".join(blocks)


def pcd_seeds():
    # VLP-16: the first 48 points, binary and ascii.
    lines, body = split_pcd(read("vlp16_indoor_room.pcd"))
    step = point_step(lines)
    n = 48
    points = body[:n * step]
    write("fuzz_pcd", "vlp16_head_binary.pcd", make_header(lines, n, 1, "binary") + points)
    types = header_value(lines, "TYPE")
    sizes = [int(s) for s in header_value(lines, "SIZE")]
    fmt = {("F", 4): "f", ("F", 8): "d", ("U", 1): "B", ("U", 2): "H", ("U", 4): "I",
           ("I", 1): "b", ("I", 2): "h", ("I", 4): "i"}
    rows = []
    for p in range(16):
        offset, words = p * step, []
        for t, s in zip(types, sizes):
            (v,) = struct.unpack_from("<" + fmt[(t, s)], points, offset)
            words.append(repr(v) if t == "F" else str(v))
            offset += s
        rows.append(" ".join(words))
    write("fuzz_pcd", "vlp16_head_ascii.pcd", make_header(lines, 16, 1, "ascii") + ("\n".join(rows) + "\n").encode())
    sizes_xyz = sizes
    write("fuzz_pcd", "vlp16_head_compressed.pcd",
          make_header(lines, 24, 1, "binary_compressed") + compressed_body(points[:24 * step], sizes_xyz))

    # Kinect v2 stairs: an organized 8 x 4 block from the top-left corner.
    lines, body = split_pcd(read("kinect2_stairs_frontal.pcd"))
    step, width = point_step(lines), int(header_value(lines, "WIDTH")[0])
    block = b"".join(body[(r * width + 200) * step:(r * width + 208) * step] for r in range(200, 204))
    write("fuzz_pcd", "kinect2_stairs_8x4_binary.pcd", make_header(lines, 8, 4, "binary") + block)

    # Kinect v1 grabber frame: binary_compressed, a 16 x 4 block re-compressed.
    lines, body = split_pcd(read("kinect_grabber_frame.pcd"))
    step, width, height = point_step(lines), 640, 480
    compressed, uncompressed = struct.unpack_from("<II", body)
    fields_first = lzf_decompress(body[8:8 + compressed], uncompressed)
    sizes = [int(s) for s in header_value(lines, "SIZE")]
    n_all = width * height
    aos = bytearray(n_all * step)
    offset = 0
    for s in sizes:
        block = fields_first[n_all * offset:n_all * (offset + s)]
        for p in range(n_all):
            aos[p * step + offset:p * step + offset + s] = block[p * s:(p + 1) * s]
        offset += s
    sub = b"".join(bytes(aos[(r * width + 300) * step:(r * width + 316) * step]) for r in range(200, 204))
    write("fuzz_pcd", "kinect_grabber_16x4_compressed.pcd",
          make_header(lines, 16, 4, "binary_compressed") + compressed_body(sub, sizes))

    # Hand-made: v0.6 POINTS only, comments, COUNT > 1, padding, F8, signed types.
    write("fuzz_pcd", "v06_points_only_ascii.pcd", (
        "# old style: no WIDTH / HEIGHT\nVERSION .6\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nPOINTS 3\n"
        "DATA ascii\n1 2 3\n-1.5 0.25 nan\n+4 5e-3 inf\n").encode())
    write("fuzz_pcd", "count_padding_ascii.pcd", (
        "VERSION 0.7\nFIELDS x y z _ normal\nSIZE 8 8 8 1 4\nTYPE F F F U F\nCOUNT 1 1 1 3 3\n"
        "WIDTH 2\nHEIGHT 1\nVIEWPOINT 1 2 3 0 0 0 1\nPOINTS 2\nDATA ascii\n"
        "0.5 1.5 2.5 0 0 0 0 0 1\n-0.5 -1.5 -2.5 1 2 3 1 0 0\n").encode())
    ints = struct.pack("<fffbhiBHI", 1.0, 2.0, 0.5, -3, -300, -70000, 200, 60000, 4000000000)
    write("fuzz_pcd", "all_types_binary.pcd", (
        "VERSION 0.7\nFIELDS x y z a b c d e f\nSIZE 4 4 4 1 2 4 1 2 4\nTYPE F F F I I I U U U\n"
        "COUNT 1 1 1 1 1 1 1 1 1\nWIDTH 1\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA binary\n").encode() + ints)
    write("fuzz_pcd", "empty_binary.pcd", (
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 0\nHEIGHT 1\n"
        "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA binary\n").encode())
    write("fuzz_pcd", "no_xyz_ascii.pcd", (
        "VERSION 0.7\nFIELDS intensity\nSIZE 2\nTYPE U\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ascii\n7 8\n").encode())


def compressed_body(aos, sizes):
    raw = to_fields_first(aos, sizes)
    packed = lzf_compress(raw)
    assert lzf_decompress(packed, len(raw)) == raw
    return struct.pack("<II", len(packed), len(raw)) + packed


# --------------------------------------------------------- PointCloud2View
def field(name, offset, datatype, count=1):
    name = name.encode()
    return bytes([len(name)]) + name + struct.pack("<IBI", offset, datatype, count)


def layout(fields, point_step, row_step, width, height, flags):
    return bytes([len(fields)]) + b"".join(fields) + struct.pack("<IIIIB", point_step, row_step, width, height, flags)


def pointcloud2_seeds():
    lines, body = split_pcd(read("vlp16_indoor_room.pcd"))
    step, n = point_step(lines), 40
    vlp_fields = [field("x", 0, 7), field("y", 4, 7), field("z", 8, 7), field("intensity", 12, 2),
                  field("return_type", 13, 2), field("channel", 14, 4), field("azimuth", 16, 7),
                  field("elevation", 20, 7), field("distance", 24, 7), field("time_stamp", 28, 6)]
    write("fuzz_pointcloud2_view", "vlp16_40_points",
          layout(vlp_fields[:8], step, step * n, n, 1, 0) + body[:step * n])
    write("fuzz_pointcloud2_view", "vlp16_40_points_pff",
          layout(vlp_fields[:8], step, step * n, n, 1, 2) + body[:step * n])
    # The same points as big-endian float64 x y z in a 2 x 20 organized cloud with row padding.
    rows = b""
    for r in range(2):
        row = b""
        for c in range(20):
            x, y, z = struct.unpack_from("<fff", body, (r * 20 + c) * step)
            row += struct.pack(">ddd", x, y, z)
        rows += row + b"\0" * 8
    write("fuzz_pointcloud2_view", "f64_big_endian_organized",
          layout([field("z", 16, 8), field("y", 8, 8), field("x", 0, 8)], 24, 24 * 20 + 8, 20, 2, 3) + rows)
    # Kinect v2 x y z rgba, 16 points.
    lines, body = split_pcd(read("kinect2_stairs_frontal.pcd"))
    step, width = point_step(lines), 512
    pts = body[(210 * width + 256) * step:(210 * width + 272) * step]
    write("fuzz_pointcloud2_view", "kinect2_xyzrgba_16",
          layout([field("x", 0, 7), field("y", 4, 7), field("z", 8, 7), field("rgba", 12, 6)], 16, 256, 16, 1, 2) + pts)
    # Edge cases: empty, count > 1, missing z, wrong datatype, truncated data, zero height.
    write("fuzz_pointcloud2_view", "empty_cloud", layout([field("x", 0, 7), field("y", 4, 7), field("z", 8, 7)], 12, 0, 0, 1, 0))
    write("fuzz_pointcloud2_view", "count_3_normal",
          layout([field("x", 0, 7), field("y", 4, 7), field("z", 8, 7), field("normal", 12, 7, 3)], 24, 48, 2, 1, 2)
          + f32(1, 2, 0.3, 0, 0, 1, -1, 0.5, 0.1, 1, 0, 0))
    write("fuzz_pointcloud2_view", "missing_z", layout([field("x", 0, 7), field("y", 4, 7)], 8, 8, 1, 1, 0) + f32(1, 2))
    write("fuzz_pointcloud2_view", "int_xyz", layout([field("x", 0, 5), field("y", 4, 5), field("z", 8, 5)], 12, 12, 1, 1, 0) + bytes(12))
    write("fuzz_pointcloud2_view", "truncated",
          layout([field("x", 0, 7), field("y", 4, 7), field("z", 8, 7)], 12, 24, 2, 1, 0) + f32(1, 2, 3, 4, 5))
    write("fuzz_pointcloud2_view", "nan_inf_points",
          layout([field("x", 0, 7), field("y", 4, 7), field("z", 8, 7)], 12, 36, 3, 1, 2)
          + f32(float("nan"), 1, 0.2, float("inf"), 0, 0.2, 1e38, -1e38, 0.2))


# ------------------------------------------------------------- map_server
def pgm_crop(data, x0, y0, w, h):
    """A P5 crop of the willow map, keeping the 255 maxval."""
    parts, pos = [], 2
    while len(parts) < 3:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        start = pos
        while data[pos:pos + 1].isdigit():
            pos += 1
        parts.append(int(data[start:pos]))
    width, _, maxval = parts
    raster = data[pos + 1:]
    rows = b"".join(raster[(y0 + r) * width + x0:(y0 + r) * width + x0 + w] for r in range(h))
    return w, h, maxval, rows


def map_seed(name, yaml, pgm):
    yaml = yaml.encode()
    write("fuzz_map_server", name, struct.pack("<H", len(yaml)) + yaml + pgm)


def map_seeds():
    yaml = read("willow-2010-02-18-0.10.yaml").decode()
    yaml = yaml.replace("willow-2010-02-18-0.10.pgm", "map.pgm")
    willow = read("willow-2010-02-18-0.10.pgm")
    # A 24 x 16 corner of the office: free, unknown and occupied pixels.
    w, h, maxval, rows = pgm_crop(willow, 150, 300, 24, 16)
    assert len(set(rows)) > 3
    p5 = b"P5\n# cropped from willow-2010-02-18-0.10.pgm\n%d %d\n%d\n" % (w, h, maxval) + rows
    map_seed("willow_crop_trinary", yaml, p5)
    map_seed("willow_crop_scale_negate", yaml.replace("negate: 0", "negate: 1") + "mode: scale\n", p5)
    ascii_rows = "\n".join(" ".join(str(v) for v in rows[r * w:(r + 1) * w]) for r in range(h))
    p2 = ("P2\n%d %d\n%d\n" % (w, h, maxval) + ascii_rows + "\n").encode()
    map_seed("willow_crop_p2_raw", yaml + "mode: raw\n", p2)
    quoted = ("image: \"map.pgm\"  # quoted\nresolution: 0.05\norigin: [-12.5, -3.25, 1.5707963]\n"
              "negate: false\noccupied_thresh: 0.9\nfree_thresh: 0.1\nmode: 'trinary'\n")
    map_seed("quoted_values", quoted, p5)
    # A 16-bit image cut from the Kinect depth PGM (big-endian samples).
    depth = read("kinect_grabber_depth_mm.pgm")
    header_end = depth.index(b"65535\n") + 6
    raster = depth[header_end:]
    rows16 = b"".join(raster[(240 + r) * 1280 + 640:(240 + r) * 1280 + 640 + 16] for r in range(6))
    map_seed("depth16_crop", yaml, b"P5 8 6 65535\n" + rows16)
    map_seed("missing_image_key", "resolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n", b"P5 1 1 255\n\x00")
    map_seed("one_pixel", yaml, b"P5\n1 1\n255\n\xfe")


# ------------------------------------------------------------ CARMEN logs
def carmen_seeds():
    text = read("mit-csail.clf").decode()
    lines = text.split("\n")
    comments = [l for l in lines if l.startswith("#")]
    flaser = [l for l in lines if l.startswith("FLASER")]
    write("fuzz_carmen_log", "head_2_flaser", b"\0" + ("\n".join(comments[:3] + flaser[:2]) + "\n").encode())
    write("fuzz_carmen_log", "flaser_1000", b"\0" + (flaser[1000] + "\n").encode())
    # An ODOM line from a FLASER's odometry fields, a PARAM line, blank lines and CRLF.
    words = flaser[0].split()
    n = int(words[1])
    odom = "ODOM %s %s %s 0.25 -0.1 0 %s %s %s" % (words[n + 5], words[n + 6], words[n + 7], words[n + 8], words[n + 9], words[n + 10])
    mixed = "PARAM robot_front_laser_max 81.9\n\n%s\r\n%s\nSYNC 1\n" % (odom, " ".join(words[:2] + words[2:2 + n] + words[2 + n:]))
    write("fuzz_carmen_log", "odom_param_mixed", b"\0" + mixed.encode())
    write("fuzz_carmen_log", "short_flaser",
          b"\0FLASER 5 1.0 2.5 81.91 -1 0.0 1 2 0.5 1 2 0.5 1288971620.0 nohost 0.01\n")
    write("fuzz_carmen_log", "options_270deg", b"\1" + f64(1.5 * math.pi, 30.0, 0.1)
          + b"FLASER 3 0.5 40 29.9 0 0 0 0 0 0 1.0 h 2.0\nODOM 0 0 0 0 0 0 1.5 h 2.5\n")
    write("fuzz_carmen_log", "bad_count", b"\0FLASER 2.5 1 2 3 4 5 6 7 8 9 10 11 12\n")


# ------------------------------------------------------------ depth image
def pff_mask(**fields):
    order = ["robot_height_m", "pose", "matrix", "floor_tolerance_m", "min_obstacle_height_m", "hole_depth_m",
             "fov_deg", "resolution_deg", "range_min_m", "range_max_m", "detect_holes", "min_hole_points",
             "wall_policy", "fixed_wall_distance_m", "no_return"]
    mask, payload = 0, b""
    for bit, name in enumerate(order):
        if name not in fields:
            continue
        mask |= 1 << bit
        v = fields[name]
        if name == "pose":
            payload += f32(*v)
        elif name in ("detect_holes", "wall_policy", "no_return"):
            payload += bytes([v])
        elif name == "min_hole_points":
            payload += struct.pack("<I", v)
        else:
            payload += f32(v)
    return struct.pack("<H", mask) + payload


OPTICAL_POSE = (0.0, 0.0, 0.55, -math.pi / 2, 0.0, -math.pi / 2)


def depth_seeds():
    depth = read("kinect_grabber_depth_mm.pgm")
    raster = depth[depth.index(b"65535\n") + 6:]

    def sample(w, h):
        step_x, step_y = 640 // w, 480 // h
        out = []
        for r in range(h):
            for c in range(w):
                (v,) = struct.unpack_from(">H", raster, ((r * step_y) * 640 + c * step_x) * 2)
                out.append(v)
        return out

    def intrinsics(w, h, flags, k=1.0):
        scale = w / 640.0
        return bytes([w - 1, h - 1, flags]) + f32(525 * scale, 525 * scale, 0.5, 0.5, 0.001 * k, 0.5, 5.0)

    w, h = 32, 24
    pixels = sample(w, h)
    u16 = struct.pack("<%dH" % len(pixels), *pixels)
    fl = f32(*[v * 0.001 for v in pixels])
    write("fuzz_depth_image", "kinect_32x24_u16", intrinsics(w, h, 1) + pff_mask(pose=OPTICAL_POSE) + u16)
    write("fuzz_depth_image", "kinect_32x24_float",
          intrinsics(w, h, 5) + pff_mask(pose=OPTICAL_POSE, fov_deg=60.0, resolution_deg=0.5) + fl)
    write("fuzz_depth_image", "kinect_32x24_levelled",
          intrinsics(w, h, 3) + pff_mask(pose=OPTICAL_POSE) + f32(0.4, -9.7, 1.2) + u16)
    w, h = 64, 48
    pixels = sample(w, h)
    write("fuzz_depth_image", "kinect_64x48_stairs_params",
          intrinsics(w, h, 1) + pff_mask(pose=OPTICAL_POSE, robot_height_m=0.3, wall_policy=1, no_return=1,
                                        min_hole_points=1) + struct.pack("<%dH" % len(pixels), *pixels))
    write("fuzz_depth_image", "one_pixel", bytes([0, 0, 1]) + f32(1, 1, 0.5, 0.5, 0.001, 0, 10) + pff_mask() + b"\xe8\x03")
    write("fuzz_depth_image", "bad_cx", bytes([7, 7, 0]) + f32(100, 100, 50, 3.5, 0.001, 0.5, 5) + pff_mask() + b"\x10\x10")


# ----------------------------------------------------------- PFF params
def pff_seeds():
    lines, body = split_pcd(read("vlp16_indoor_room.pcd"))
    step = point_step(lines)
    xyz = b"".join(body[p * step:p * step + 12] for p in range(0, 14831, 58))  # 256 points around the room
    write("fuzz_pff_params", "vlp16_defaults", pff_mask() + b"\0" + xyz)
    write("fuzz_pff_params", "vlp16_paper_params",
          pff_mask(robot_height_m=0.4, pose=(0.0, 0.0, 0.45, 0.0, 0.0, 0.0), fov_deg=180.0, resolution_deg=1.0,
                   range_max_m=8.0) + b"\0" + xyz)
    write("fuzz_pff_params", "vlp16_levelled", pff_mask(detect_holes=0, no_return=2) + b"\1" + f32(0.3, -0.2, 9.7) + xyz)
    lines, body = split_pcd(read("kinect2_stairs_frontal.pcd"))
    step = point_step(lines)
    stairs = b"".join(body[p * step:p * step + 12] for p in range(0, 512 * 424, 829))
    write("fuzz_pff_params", "kinect2_stairs_holes",
          pff_mask(pose=OPTICAL_POSE, wall_policy=1, min_hole_points=1, hole_depth_m=0.05) + b"\0" + stairs)
    write("fuzz_pff_params", "nan_inf_cloud", pff_mask() + b"\0" + f32(
        float("nan"), 0, 0, float("inf"), 1, 0, 0, float("-inf"), 0.1, 3e38, 3e38, 0.2, 1e-30, 1e-30, 0.1, 1, 0, 0.2))
    write("fuzz_pff_params", "raw_matrix_not_rotation", struct.pack("<H", 4) + f32(1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1, 0.4) + b"\0" + f32(1, 0, 0.2))
    write("fuzz_pff_params", "fine_bins", pff_mask(resolution_deg=0.05) + b"\0" + xyz[:120])


# ----------------------------------------------------------------- floors
def floors_seeds():
    def delta(target, dt_ms, dv, repeat=1):
        return bytes([target | ((repeat - 1) << 3)]) + struct.pack("<hh", dt_ms, dv)

    def raw(target, t, v):
        return bytes([target | 4]) + f64(t, v)

    header = struct.pack("<II", 0, 0)
    # 10 Hz barometer: still, 3 m up the stairs (-35 Pa over 12 s), still, back down, with +-1 Pa noise.
    trace = raw(0, 1000.0, 101325.0)
    for phase, (seconds, rate) in enumerate([(40, 0.0), (12, -35.0 / 12), (40, 0.0), (12, 35.0 / 12), (30, 0.0)]):
        for k in range(seconds * 10 // 2):
            trace += delta(0, 100, int(round(rate + 10)), 1) + delta(0, 100, int(round(rate - 10)), 1)
    write("fuzz_floors", "baro_stairs_up_down", header + trace)
    # 50 Hz accelerometer: rest, +1 m/s^2 for 2 s, cruise 6 s, -1 m/s^2 for 2 s, rest; the
    # barometer at 10 Hz falls 12 Pa per metre climbed, fed second by second between the samples.
    ride = raw(1, 0.0, 9.81) + raw(2, 0.0, 101325.0)
    level = 0
    for seconds, acc_mm, pa_per_tick in [(6, 0, 0), (2, 1000, -12), (6, 0, -24), (2, -1000, -12), (6, 0, 0)]:
        ride += delta(1, 20, acc_mm - level) + delta(1, 20, 0, 32) + delta(1, 20, 0, 17)
        level = acc_mm
        ride += delta(2, 100, pa_per_tick, 10)
        for _ in range(seconds - 1):
            ride += delta(1, 20, 0, 32) + delta(1, 20, 0, 18) + delta(2, 100, pa_per_tick, 10)
    write("fuzz_floors", "elevator_ride", header + ride)
    # Bad samples: NaN, inf, backwards and repeated time, out of range, a gap, a stuck sensor, resets.
    bad = (raw(0, 1.0, 101325.0) + raw(0, float("nan"), 101325.0) + raw(0, 2.0, float("inf")) + raw(0, 0.5, 101325.0)
           + raw(0, 2.0, 1e9) + raw(0, 100.0, 101320.0) + delta(0, 100, 0, 32) * 30 + bytes([3 | 4]) + bytes([3])
           + raw(1, 5.0, float("-inf")) + raw(1, 5.0, 9.8) + raw(1, 5.0, 9.8) + raw(1, 10.0, 200.0) + delta(1, 1, 0, 32) * 200
           + raw(2, 5.0, float("nan")))
    write("fuzz_floors", "bad_samples", header + bad)
    # Parameters from the input: a 1 s window at 1000 Hz history, 2 floors; elevator at 10 kHz max rate.
    params = struct.pack("<I", (1 << 1) | (1 << 14) | (1 << 19)) + f64(1.0, 1000.0) + struct.pack("<H", 2)
    params += struct.pack("<I", (1 << 11) | (1 << 12)) + f64(20.0, 10000.0)
    write("fuzz_floors", "params_extremes", params + trace[:2000] + ride[:2000])


# ------------------------------------------------------------- frontiers
def frontier_seed(name, w, h, cells, median=3, min_cells=3, flags=0, polygon=(), thresholds=None, edits=b""):
    out = bytes([w - 1, h - 1, median, min_cells, flags])
    if thresholds:
        out += f32(*thresholds)
    out += bytes([len(polygon)])
    for x, y in polygon:
        out += f64(x, y) if flags & 2 else struct.pack("<bb", x, y)
    out += struct.pack("<%db" % len(cells), *cells)
    write("fuzz_frontiers", name, out + edits)


def frontier_seeds():
    willow = read("willow-2010-02-18-0.10.pgm")

    def ros_cells(x0, y0, w, h):
        _, _, _, rows = pgm_crop(willow, x0, y0, w, h)
        cells = []
        for j in range(h):  # grid row j is image row h - 1 - j
            for i in range(w):
                v = rows[(h - 1 - j) * w + i]
                p = (255 - v) / 255.0
                cells.append(100 if p > 0.65 else (0 if p < 0.196 else -1))
        return cells

    edit = lambda i, j, w, h, v: struct.pack("<BBBBb", i, j, w, h, v)
    cells = ros_cells(130, 280, 64, 64)
    assert -1 in cells and 0 in cells and 100 in cells
    frontier_seed("willow_64x64", 64, 64, cells, edits=edit(10, 10, 7, 7, 0) + edit(40, 5, 3, 6, 100) + edit(0, 0, 1, 1, -1))
    frontier_seed("willow_64x64_median5_area", 64, 64, cells, median=5, polygon=[(-2, -6), (50, -6), (40, 50), (-2, 30)],
                  edits=edit(20, 20, 7, 2, 0) + edit(63, 63, 3, 3, 0))
    cells = ros_cells(200, 250, 40, 24)
    frontier_seed("willow_40x24_rotated_thresholds", 40, 24, cells, flags=5, thresholds=(0.3, 0.6), min_cells=1,
                  edits=edit(5, 5, 4, 4, 50) + edit(30, 2, 7, 7, -1))
    # Hand-made: an open room with a door to unknown space, 12 x 9.
    room = []
    for j in range(9):
        for i in range(12):
            wall = i in (0, 8) or j in (0, 8)
            room.append(-1 if i > 8 else (0 if (not wall or (i == 8 and j == 4)) else 100))
    frontier_seed("room_door", 12, 9, room, median=1, min_cells=1, edits=edit(9, 3, 2, 3, 0))
    frontier_seed("self_intersecting_area", 12, 9, room, polygon=[(0, 0), (10, 10), (10, 0), (0, 10)])
    frontier_seed("raw_double_area", 12, 9, room, flags=2, polygon=[(-1.0, -2.0), (1.5, -2.0), (1.0, 0.5)])
    frontier_seed("one_cell", 1, 1, [0])


# ---------------------------------------------------------- mapping targets
def ray_to_box(px, py, angle, hx, hy):
    """Distance from (px, py) inside the box |x| <= hx, |y| <= hy to its wall along angle."""
    c, s = math.cos(angle), math.sin(angle)
    best = float("inf")
    if c > 1e-12:
        best = min(best, (hx - px) / c)
    if c < -1e-12:
        best = min(best, (-hx - px) / c)
    if s > 1e-12:
        best = min(best, (hy - py) / s)
    if s < -1e-12:
        best = min(best, (-hy - py) / s)
    return best


def grid_bytes(w, h, raw=None):
    """The grid of fuzz/grid_input.hpp: w x h cells, default 0.1 m geometry or raw (res, ox, oy, oyaw)."""
    if raw is None:
        return bytes([w - 1, h - 1, 0])
    return bytes([w - 1, h - 1, 1]) + f64(*raw)


def room_ranges(pose, n, angle_min, increment, hx=1.5, hy=1.2, range_max=8.0):
    x, y, yaw = pose
    out = []
    for k in range(n):
        r = ray_to_box(x, y, yaw + angle_min + k * increment, hx, hy)
        out.append(r if r < range_max else float("inf"))
    return out


def insert_scan_seed(name, grid, pose, ranges, flags=0, params=(), header=(-math.pi, math.radians(2.0), 0.05, 8.0),
                     depth=None):
    out = grid + bytes([flags]) + f32(*params) + f32(*header) + f64(*pose)
    if depth is not None:
        out += f64(depth)
    write("fuzz_insert_scan", name, out + f32(*ranges))


def insert_scan_seeds():
    pose = (0.1, -0.2, 0.3)
    ranges = room_ranges(pose, 180, -math.pi, math.radians(2.0))
    insert_scan_seed("room_180_beams", grid_bytes(40, 32), pose, ranges)
    # No returns: +inf, exactly range_max, beyond it; a header with range_max = inf.
    mixed = list(ranges[:60]) + [float("inf"), 8.0, 9.5, float("nan"), float("-inf"), -1.0, 0.01, 0.0] * 4
    insert_scan_seed("no_return_and_invalid", grid_bytes(40, 32), pose, mixed, flags=3, params=(2.0, 0.3))
    insert_scan_seed("range_max_inf", grid_bytes(40, 32), pose, ranges[:90] + [1e12, 1e30, 3e38],
                     header=(-math.pi, math.radians(2.0), 0.05, float("inf")))
    insert_scan_seed("mark_hits_depth", grid_bytes(40, 32), pose, ranges, flags=4 | 8, depth=0.3)
    # A rotated grid far from the sensor, a fine grid, and corner-exact beams.
    insert_scan_seed("far_rotated_grid", grid_bytes(64, 64, (0.05, 1e6, -1e6, 0.7)), (1e6 + 1.0, -1e6 + 1.0, 0.2),
                     ranges[:64], flags=4, depth=5.0)
    insert_scan_seed("corner_beams", grid_bytes(8, 8, (1.0, 0.0, 0.0, 0.0)), (4.0, 4.0, 0.0),
                     [math.sqrt(2.0) * 2] * 8, header=(math.pi / 4, math.pi / 2, 0.0, 10.0))
    # Absurd values: a pose at 1e300, a denormal resolution, NaN everywhere.
    insert_scan_seed("pose_1e300", grid_bytes(16, 16), (1e300, -1e300, 1e300), [1.0, 3e38, 5.0])
    insert_scan_seed("denormal_resolution", grid_bytes(16, 16, (5e-324, 0.0, 0.0, 0.0)), (0.0, 0.0, 0.0),
                     [1.0, 2.0, float("inf")])
    insert_scan_seed("nan_header_and_pose", grid_bytes(16, 16), (float("nan"), 0.0, float("inf")), [1.0, 2.0],
                     header=(float("nan"), float("inf"), -1.0, float("nan")), flags=4, depth=float("nan"))


def vlp16_points(count, stride):
    lines, body = split_pcd(read("vlp16_indoor_room.pcd"))
    step = point_step(lines)
    return b"".join(body[p * step:p * step + 12] for p in range(0, count * stride, stride))


def pose6(x, y, z, roll, pitch, yaw):
    return f64(x, y, z, roll, pitch, yaw)


def cloud_insertion_seeds():
    xyz = vlp16_points(512, 28)  # 512 points around the room, x y z floats
    grid = grid_bytes(64, 64)
    write("fuzz_cloud_insertion", "vlp16_512_level", grid + b"\0" + pose6(0.0, 0.0, 0.45, 0.0, 0.0, 0.0) + xyz)
    write("fuzz_cloud_insertion", "vlp16_tilted_two_frames",
          grid + bytes([8]) + pose6(0.2, -0.1, 0.45, 0.05, -0.08, 0.4) + pose6(0.5, 0.1, 0.45, -0.03, 0.02, 1.2) + xyz)
    write("fuzz_cloud_insertion", "band_params_no_clearing",
          grid + bytes([1 | 2]) + f32(-0.3, 1.5, 4.0) + pose6(0.0, 0.0, 0.45, 0.0, 0.0, 0.0) + xyz[:1200])
    # A raw matrix that is not a rotation (scale 2 and a shear), and one at 1e300.
    raw = f64(2.0, 0.5, 0.0, 0.1, 0.0, 2.0, 0.0, -0.2, 0.0, 0.0, 1.0, 0.45)
    write("fuzz_cloud_insertion", "raw_non_rigid_matrix", grid + bytes([4]) + raw + xyz[:1200])
    write("fuzz_cloud_insertion", "pose_1e300",
          grid + bytes([8]) + pose6(1e300, -1e300, 0.45, 0.0, 0.0, 0.0) + pose6(1e30, 0.0, 0.45, 1e300, 0.0, 0.0) + xyz[:600])
    # A sensor 1e18 m away seeing points next to the origin: with range_max_m =
    # 3e38 the float range test squares to inf, and the free-space rays start far off the grid.
    far = b"".join(f32(-1e18 + k * 1e11, -3e17 + k * 7e10, 0.0) for k in range(8))
    write("fuzz_cloud_insertion", "far_sensor_near_points",
          grid + bytes([1]) + f32(-1.0, 1.0, 3e38) + pose6(1e18, 3e17, 0.0, 0.0, 0.0, 0.0) + far)
    write("fuzz_cloud_insertion", "nan_inf_points", grid_bytes(16, 16, (0.25, -2.0, -2.0, 0.3)) + b"\0"
          + pose6(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
          + f32(float("nan"), 0, 0.2, float("inf"), 1, 0.2, 3e38, -3e38, 0.2, 1e-45, 1e-45, 0.2, 1.0, 1.0, 0.2,
                1.99, 1.99, 0.2, -2.0, -2.0, 0.2))


# -------------------------------------------------------------- localization
def amcl_record(dx_mm=0, dy_mm=0, dyaw_mrad=0, force=False):
    return bytes([16 if force else 0]) + struct.pack("<hhh", dx_mm, dy_mm, dyaw_mrad)


def amcl_seeds():
    drive = b"".join(amcl_record(300, 0, 100) for _ in range(12))
    write("fuzz_amcl", "global_drive", b"\0" + drive)
    gauss = f64(0.2, -0.1, 0.3, 0.01, 0.01, 0.05)
    turns = b"".join(amcl_record(250, 40, -300) for _ in range(6)) + amcl_record(0, 0, 700) * 3
    write("fuzz_amcl", "gaussian_omni_turns", bytes([3]) + gauss + turns)
    # Raw odometry, headers, ranges and sensor poses, NaN and inf among them.
    header = f64(5.0) + f32(-math.pi, math.radians(10.0), 0.05, 8.0)
    ranges = room_ranges((0.0, 0.0, 0.0), 36, -math.pi, math.radians(10.0), 1.95, 1.45)
    raw_scan = bytes([36]) + f32(*[r if k % 5 else float("nan") for k, r in enumerate(ranges)])
    bad = (bytes([1]) + f64(float("nan"), 0.0, 0.0)
           + bytes([1 | 2]) + f64(0.5, 0.0, 0.0) + f64(6.0) + f32(float("nan"), float("inf"), -1.0, float("nan"))
           + bytes([4 | 8]) + struct.pack("<hhh", 300, 0, 0) + raw_scan + f64(0.1, 0.0, float("inf"))
           + bytes([1 | 4 | 16]) + f64(1.0, 0.0, 0.0) + bytes([4]) + f32(float("inf"), -0.0, 1e-45, 3e38)
           + bytes([2]) + struct.pack("<hhh", 300, 0, 0) + header)
    write("fuzz_amcl", "bad_then_good", b"\0" + bad + drive[:28])
    write("fuzz_amcl", "raw_ranges_sensor_offset",
          b"\0" + (bytes([4 | 8]) + struct.pack("<hhh", 300, 0, 50) + raw_scan + f64(0.1, 0.0, 0.0)) * 4)
    write("fuzz_amcl", "refused_initialize", bytes([2]) + f64(0.0, 0.0, 0.0, -1.0, 0.01, float("nan")) + drive[:35])


def ekf_seeds():
    dt = f64(0.1)
    # Unicycle: drive, range-bearing fixes to (4, 2), pose fixes; a landmark from the input.
    rb = lambda z, bearing: bytes([1]) + f64(z, bearing) + f64(0.01, 0.0004)
    pose_fix = bytes([1 | 2 | 4]) + f64(0.1, 0.0, 0.05) + f64(0.01, 0, 0, 0, 0.01, 0, 0, 0, 0.003)
    unicycle = b"".join(bytes([0]) + dt + f64(1.0, 0.1) + rb(4.4, 0.45) for _ in range(8)) + pose_fix + bytes([16, 17])
    write("fuzz_ekf", "unicycle_range_bearing", bytes([0, 1]) + f64(0.05, 0.02, 4.0, 2.0) + unicycle)
    write("fuzz_ekf", "unicycle_gated", bytes([0, 0]) + b"".join(
        bytes([0]) + dt + f64(1.0, 0.0) + bytes([1 | 8 | 32]) + f64(4.4, 0.4) + f64(0.01, 0.0004) + f64(0.99)
        for _ in range(6)))
    # Constant velocity: position and velocity fixes, one with a full (asymmetric) R.
    cv = b"".join(bytes([0]) + dt + bytes([1]) + f64(0.1 * k, 0.05 * k) + f64(0.01, 0.01) for k in range(8))
    cv += bytes([3 | 4]) + f64(1.0, 0.5) + f64(0.1, 0.05, 0.0, 0.1) + bytes([1 | 8]) + f64(100.0, 0.0) + f64(1, 1) + f64(9.21)
    write("fuzz_ekf", "constant_velocity_fixes", bytes([1, 2]) + f64(0, 0, 1, 0.5) + f64(1, 1, 1, 1) + cv)
    # Attitude/vertical: IMU steps at rest and tilted, roll/pitch and height fixes.
    imu = f64(0.01, -0.02, 0.1, 0.0, 0.0, 9.81)
    av = b"".join(bytes([0]) + f64(0.01) + imu for _ in range(10))
    av += bytes([1]) + f64(0.01, -0.02) + f64(1e-4, 1e-4) + bytes([3]) + f64(0.3) + f64(0.01)
    av += bytes([0]) + f64(0.01) + f64(0.5, 0.5, 0.0, 1.0, -2.0, 9.0) + bytes([16, 17, 19])
    write("fuzz_ekf", "attitude_vertical_imu", bytes([2, 0]) + av)
    # UAV: commands, velocity observations (printed rotation), pose fixes.
    uav = b"".join(bytes([0]) + f64(0.05) + f64(0.05, -0.1, 0.2, 0.3)
                   + bytes([1]) + f64(0.4, -0.2, 0.2, 0.05, -0.1, 0.3) + f64(0.01, 0.01, 0.01, 1e-4, 1e-4, 1e-3)
                   for _ in range(5))
    uav += bytes([3]) + f64(1.0, 0.5, 1.2, 0.05, -0.1, 3.1) + f64(0.01, 0.01, 0.01, 1e-3, 1e-3, 1e-3)
    write("fuzz_ekf", "uav_commands_and_fixes", bytes([3, 4]) + uav)
    # Bad values: NaN, negative, 1e300 and denormal dt; inf and negative R; a probability outside (0, 1).
    bad = (bytes([0]) + f64(float("nan"), 1.0, 0.0) + bytes([0]) + f64(-0.1, 1.0, 0.0) + bytes([0]) + f64(1e300, 1.0, 0.0)
           + bytes([0]) + f64(5e-324, 1e300, -1e300) + bytes([0]) + f64(1e100, 1.0, 1.0)
           + bytes([1]) + f64(4.4, 0.4) + f64(float("inf"), 1.0) + bytes([1]) + f64(4.4, 0.4) + f64(-1.0, -1.0)
           + bytes([1 | 8 | 32]) + f64(4.4, 0.4) + f64(1.0, 1.0) + f64(1.5)
           + bytes([3]) + f64(1e300, -1e300, 1e300) + f64(1e-300, 1e-300, 1e-300)
           + bytes([16, 17]))
    write("fuzz_ekf", "unicycle_bad_values", bytes([0, 0]) + bad)
    write("fuzz_ekf", "uav_bad_params", bytes([3, 1]) + f64(9.81, -0.5, 5.0, 2.0, 3.0, 0.5, 0.01, 0.05))


def hybrid_record(kind, stamp_ms=None, stamp=None, values=(0.0, 0.0, 0.0), covariance=None):
    op = kind | (8 if covariance is not None else 0)
    if stamp_ms is not None:
        out = bytes([op | 4]) + struct.pack("<h", stamp_ms)
    else:
        out = bytes([op]) + f64(stamp)
    if kind in (0, 1):
        out += f64(*values)
        if covariance is not None:
            out += f64(*covariance)
    return out


def hybrid_seeds():
    # 10 Hz AMCL and 20 Hz IMU estimates across the yaw cut, lookups between.
    records = hybrid_record(0, stamp=100.0, values=(1.0, 2.0, 3.1)) + hybrid_record(1, stamp_ms=0, values=(0.1, 0.0, 0.01))
    for k in range(10):
        records += hybrid_record(1, stamp_ms=50, values=(0.1, 0.01 * k, -0.01 * k))
        records += hybrid_record(2, stamp_ms=-20)
        records += hybrid_record(0, stamp_ms=70, values=(1.0 + 0.1 * k, 2.0, -3.1 + 0.02 * k))
        records += hybrid_record(2, stamp_ms=-35)
    write("fuzz_hybrid_pose", "amcl_imu_interleaved", b"\0" + records)
    # Out of order, replaced, too old (buffer of 2), gaps and extrapolation.
    params = b"\1" + struct.pack("<H", 2) + f64(0.2, 0.05)
    records = (hybrid_record(0, stamp=1.0, values=(0, 0, 0)) + hybrid_record(0, stamp=1.1, values=(1, 0, 0))
               + hybrid_record(0, stamp=1.05, values=(2, 0, 0)) + hybrid_record(0, stamp=1.05, values=(3, 0, 0))
               + hybrid_record(0, stamp=0.5, values=(4, 0, 0)) + hybrid_record(1, stamp=1.0, values=(0, 0, 0))
               + hybrid_record(1, stamp=1.5, values=(0, 0, 0)) + hybrid_record(2, stamp=1.2)
               + hybrid_record(2, stamp=1.52) + hybrid_record(2, stamp=1.56) + hybrid_record(3, stamp=0.0)
               + hybrid_record(2, stamp=1.0))
    write("fuzz_hybrid_pose", "small_buffer_order_gaps", params + records)
    # Huge finite values 10 ms apart (interpolation must not overflow), NaN and inf (refused).
    big, top = 1e308, 1.7976931348623157e308
    records = (hybrid_record(0, stamp=0.0, values=(-big, big, big), covariance=[top] * 9)
               + hybrid_record(0, stamp_ms=10, values=(big, -big, -big), covariance=[top] * 9)
               + hybrid_record(1, stamp_ms=-10, values=(-big, big, -big), covariance=[top, -top, 0, 0, 5e-324, 0, 0, 0, top])
               + hybrid_record(1, stamp_ms=10, values=(big, -big, big))
               + hybrid_record(2, stamp_ms=-3) + hybrid_record(2, stamp_ms=-4)
               + hybrid_record(0, stamp=float("nan"), values=(0, 0, 0))
               + hybrid_record(1, stamp=1.0, values=(float("inf"), 0, 0))
               + hybrid_record(0, stamp=2.0, values=(0, 0, 0), covariance=[float("nan")] + [0.0] * 8)
               + hybrid_record(2, stamp=float("nan")) + hybrid_record(2, stamp=float("-inf")))
    write("fuzz_hybrid_pose", "huge_and_non_finite", b"\0" + records)
    write("fuzz_hybrid_pose", "bad_params", b"\1" + struct.pack("<H", 1) + f64(float("nan"), -1.0))


def stepper_seeds():
    # The default 200 x 100 scanner (0.9 deg columns, 0.45 deg rows from theta
    # 120 deg up) at 0.95 m in a 5 m x 4.4 m room, the rows around the horizon.
    def reading(a, e, hx=2.5, hy=2.2, z0=0.95, height=2.6):
        theta = math.radians(120.0 - e * 0.45)
        phi = math.radians(-90.0 + a * 0.9)
        rho = ray_to_box(0.0, 0.0, phi, hx, hy)
        dz = math.cos(theta)
        s = math.sin(theta)
        r = rho / s
        z = z0 + r * dz
        if z < 0.0:
            r = -z0 / dz
        elif z > height:
            r = (height - z0) / dz
        return struct.pack("<HHf", a, e, min(r, 40.0))

    pose = pose6(0.0, 0.0, 0.95, 0.0, 0.0, 0.0)
    room = b"".join(reading(a, e) for a in range(0, 200, 2) for e in range(62, 72))
    write("fuzz_stepper_mapper", "room_slice_200x100", struct.pack("<H", 0) + b"\0" + grid_bytes(64, 64) + pose + room)
    write("fuzz_stepper_mapper", "room_no_quantise_tilted", struct.pack("<H", 0) + bytes([2])
          + grid_bytes(64, 64) + pose6(0.1, -0.2, 0.95, 0.02, -0.03, 0.5) + room[:4000])
    # The paper's 800 x 400 scanner, slice params from the input, a coarse grid.
    mask = (1 << 2) | (1 << 3)
    slice_params = f32(0.9, 0.2, 10.0) + f64(100.0)
    write("fuzz_stepper_mapper", "paper_800x400_slice_params", struct.pack("<H", mask) + struct.pack("<II", 800, 400)
          + bytes([1 | 4]) + slice_params + grid_bytes(32, 32, (0.2, -3.2, -3.2, 0.0)) + pose
          + b"".join(struct.pack("<HHf", a, e, 2.0 + 0.001 * a) for a in range(0, 800, 16) for e in (260, 266, 270)))
    # Every field from the input: microstepping 1, 1.8 deg full steps, a full turn.
    fields = (f32(1.8) + struct.pack("<III", 1, 200, 25) + f32(360.0, 45.0, 0.0, 99.0, 0.1, 12.0, 0.001, 0.0))
    write("fuzz_stepper_mapper", "all_fields_full_turn", struct.pack("<H", 0xFFF) + fields + b"\0" + grid_bytes(48, 48)
          + pose6(0.0, 0.0, 0.9, 0.0, 0.0, 0.0)
          + b"".join(struct.pack("<HHf", a, e, 2.0) for a in range(0, 200, 5) for e in range(0, 25)))
    # Bad readings: NaN, inf, negative, denormal, 1e38 ranges; steps outside the sweep.
    bad = b"".join(struct.pack("<HHf", a, e, r) for a, e, r in [
        (10, 66, float("nan")), (10, 66, float("inf")), (10, 66, -1.0), (10, 66, 1e-45), (10, 66, 1e38),
        (200, 66, 2.0), (10, 100, 2.0), (65535, 65535, 2.0), (0, 0, 0.05), (199, 99, 40.0)])
    write("fuzz_stepper_mapper", "bad_readings_far_pose", struct.pack("<H", 1 << 9) + f32(3e38) + b"\0"
          + grid_bytes(16, 16) + pose6(1e300, 0.0, 0.95, 0.0, 0.0, 0.0) + bad)
    raw = f64(1e300, 0, 0, 0.0, 0, 1, 0, 0.0, 0, 0, 1, 0.95)
    write("fuzz_stepper_mapper", "raw_matrix_tiny_step", struct.pack("<H", 1 | 2) + f32(1e-30) + struct.pack("<I", 1)
          + bytes([8]) + grid_bytes(16, 16) + raw + bad)


# ---------------------------------------------------------------- raw points, PLY, PNG
def raw_points_seed(name, spec, record_size, flags, records):
    write("fuzz_raw_points", name, bytes([len(spec)]) + spec.encode() + struct.pack("<HB", record_size, flags) + records)


def raw_points_seeds():
    lines, body = split_pcd(read("vlp16_indoor_room.pcd"))
    step = point_step(lines)
    # x y z intensity(U1) return_type(U1) channel(U2) ...: the first 24 points as
    # stored (32-byte records), then as five float32 (x, y, z, i, ring).
    raw_points_seed("vlp16_24_native", "x,y,z,i:u1,_:1,ring:u2", 32, 0, body[:24 * step])
    five = b""
    for p in range(24):
        x, y, z, intensity, _, ring = struct.unpack_from("<fffBBH", body, p * step)
        five += f32(x, y, z, float(intensity), float(ring))
    raw_points_seed("vlp16_24_five_float", "x,y,z,i,ring", 0, 0, five)
    raw_points_seed("five_float_as_16_bytes", "x,y,z,i", 0, 0, five[:100])
    big = b"".join(struct.pack(">dddhI", 1.5 * k, -2.0 * k, 0.25 * k, -k, 7 * k) for k in range(6))
    raw_points_seed("f8_big_endian", "x:f8,y:f8,z:float64,t:i2,n:u4", 0, 1, big)
    raw_points_seed("padding_stride", "x:f4,y:f4,z:f4,_:4,ring:u2", 24, 0, bytes(24 * 5))
    raw_points_seed("nan_inf", "x,y,z", 0, 0, f32(math.nan, math.inf, -math.inf, 0.0, -0.0, 1e-45))
    raw_points_seed("bad_spec", "x,y,,z:f2", 0, 0, bytes(12))


def ply_seeds():
    lines, body = split_pcd(read("vlp16_indoor_room.pcd"))
    step = point_step(lines)
    points = [struct.unpack_from("<fffBBH", body, p * step) for p in range(32)]
    header = ("element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
              "property uchar intensity\nproperty ushort ring\n" % len(points))
    face = "element face 1\nproperty list uchar int vertex_indices\n"
    text = "ply\nformat ascii 1.0\ncomment VLP-16 head\n" + header + face + "end_header\n"
    text += "".join("%r %r %r %d %d\n" % (x, y, z, i, ring) for x, y, z, i, _, ring in points) + "3 0 1 2\n"
    write("fuzz_ply", "vlp16_32_ascii.ply", text.encode())
    for order, fmt in (("<", "binary_little_endian"), (">", "binary_big_endian")):
        data = b"".join(struct.pack(order + "fffBH", x, y, z, i, ring) for x, y, z, i, _, ring in points)
        data += struct.pack(order + "B3i", 3, 0, 1, 2)
        write("fuzz_ply", "vlp16_32_%s.ply" % fmt, ("ply\nformat %s 1.0\n" % fmt + header + face + "end_header\n").encode() + data)
    types = ["char", "uchar", "short", "ushort", "int", "uint", "float", "double",
             "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"]
    all_types = ("ply\nformat ascii 1.0\nelement camera 1\nproperty float fx\nelement vertex 2\n" +
                 "".join("property %s p%d\n" % (t, k) for k, t in enumerate(types)) +
                 "property double x\nproperty double y\nproperty double z\nend_header\n525\n" +
                 " ".join(["-1"] + ["1"] * 15 + ["nan", "inf", "-inf"]) + "\n" +
                 " ".join(["0"] * 16 + ["1e308", "-1e-308", "0"]) + "\n")
    write("fuzz_ply", "all_types_ascii.ply", all_types.encode())
    write("fuzz_ply", "list_in_vertex.ply", b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
          b"property list uchar float n\nend_header\n1 2 3 4\n")
    write("fuzz_ply", "huge_count.ply", b"ply\nformat binary_little_endian 1.0\nelement vertex 4294967296\n"
          b"property float x\nproperty float y\nproperty float z\nend_header\n" + bytes(12))


def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xffffffff)


def png_file(width, height, bit_depth, color_type, raw_rows, interlace=0, extra=b""):
    """A PNG of already-filtered scanlines (each led by its filter byte)."""
    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, color_type, 0, 0, interlace)
    return (b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", ihdr) + extra +
            png_chunk(b"IDAT", zlib.compress(raw_rows, 9)) + png_chunk(b"IEND", b""))


def decode_png_gray16(data):
    """Samples of a non-interlaced 16-bit grey PNG, decoded by hand (filters 0-4)."""
    pos, idat = 8, b""
    while pos < len(data):
        (n,) = struct.unpack_from(">I", data, pos)
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        if kind == b"IHDR":
            width, height = struct.unpack_from(">II", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw, stride, rows, prev = zlib.decompress(idat), width * 2, [], bytearray(width * 2)
    for r in range(height):
        kind, line = raw[r * (stride + 1)], bytearray(raw[r * (stride + 1) + 1:(r + 1) * (stride + 1)])
        for i in range(stride):
            a, b, c = (line[i - 2] if i >= 2 else 0), prev[i], (prev[i - 2] if i >= 2 else 0)
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(struct.unpack(">%dH" % width, bytes(line)))
        prev = line
    return rows


def gray16_rows(samples):
    return b"".join(b"\0" + struct.pack(">%dH" % len(row), *row) for row in samples)


def adam7_gray16(samples):
    """Adam7 passes of 16-bit grey samples, filter 0."""
    passes = ((0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2))
    out = b""
    for x0, y0, dx, dy in passes:
        rows = [row[x0::dx] for row in samples[y0::dy]]
        if rows and rows[0]:
            out += gray16_rows(rows)
    return out


def png_seeds():
    depth = decode_png_gray16(read("kinect2_stairs_frontal_depth.png"))
    crop = [row[240:272] for row in depth[200:224]]  # 32 x 24 around the image centre, in mm
    write("fuzz_png_depth", "kinect2_stairs_32x24_u16.png", png_file(32, 24, 16, 0, gray16_rows(crop)))
    small = [row[:9] for row in crop[:7]]
    write("fuzz_png_depth", "kinect2_stairs_9x7_adam7.png", png_file(9, 7, 16, 0, adam7_gray16(small), interlace=1))
    gray8 = b"".join(b"\0" + bytes(min(255, v // 16) for v in row) for row in crop[:8])
    write("fuzz_png_depth", "gray8_32x8_gamma.png",
          png_file(32, 8, 8, 0, gray8, extra=png_chunk(b"gAMA", struct.pack(">I", 45455))))
    write("fuzz_png_depth", "gray1_13x3.png", png_file(13, 3, 1, 0, b"\0\xa5\x50\0\x5a\xa8\0\xff\xf8"))
    write("fuzz_png_depth", "rgb8_2x2.png", png_file(2, 2, 8, 2, b"\0" + bytes(6) + b"\0" + bytes(6)))
    write("fuzz_png_depth", "palette_2x2.png",
          png_file(2, 2, 1, 3, b"\0\x40\0\x80", extra=png_chunk(b"PLTE", bytes(6))))
    write("fuzz_png_depth", "gray_alpha_2x1.png", png_file(2, 1, 8, 4, b"\0\1\2\3\4"))
    write("fuzz_png_depth", "header_claims_8000x8000.png",
          png_file(8000, 8000, 16, 0, b""))


def main():
    if os.path.isdir(OUT):
        shutil.rmtree(OUT)
    pcd_seeds()
    pointcloud2_seeds()
    map_seeds()
    carmen_seeds()
    depth_seeds()
    pff_seeds()
    floors_seeds()
    frontier_seeds()
    insert_scan_seeds()
    cloud_insertion_seeds()
    amcl_seeds()
    ekf_seeds()
    hybrid_seeds()
    stepper_seeds()
    raw_points_seeds()
    ply_seeds()
    png_seeds()
    floor_calibration_seeds()
    total_files = total_bytes = 0
    for target in sorted(os.listdir(OUT)):
        files = os.listdir(os.path.join(OUT, target))
        size = sum(os.path.getsize(os.path.join(OUT, target, f)) for f in files)
        total_files += len(files)
        total_bytes += size
        print("%-24s %3d files %8d bytes" % (target, len(files), size))
    print("%-24s %3d files %8d bytes" % ("total", total_files, total_bytes))


def floor_calibration_seeds():
    """A level floor 0.5 m below with a wall, a tilted one with a gravity
    reading, and a small depth image of a floor seen by a pitched camera."""
    import math
    header = struct.pack("<B", 0) + f32(30.0, 0.02, 4.0, 0.03) + struct.pack("<HH", 99, 999)
    points = []
    for i in range(20):
        for j in range(20):
            points += [0.3 + 0.2 * i, -2.0 + 0.2 * j, -0.5]
    for k in range(40):
        points += [3.0, -1.0 + 0.05 * k, 0.2]
    write("fuzz_floor_calibration", "level_floor", header + f32(*points))
    tilt = math.radians(10.0)
    tilted = []
    for i in range(15):
        for j in range(15):
            x, y = 0.5 + 0.2 * i, -1.5 + 0.2 * j
            tilted += [x, y, -0.8 + x * math.tan(tilt)]
    header = struct.pack("<B", 1) + f32(30.0, 0.02, 4.0, 0.03) + struct.pack("<HH", 99, 999)
    write("fuzz_floor_calibration", "tilted_with_gravity",
          header + f32(-math.sin(tilt), 0.0, math.cos(tilt)) + f32(*tilted))
    header = struct.pack("<B", 2) + f32(60.0, 0.02, 4.0, 0.03) + struct.pack("<HH", 99, 999)
    depth = []
    for v in range(24):
        for u in range(32):
            # A floor 0.6 m below a camera looking 30 deg down: depth along z.
            ray_y = (v - 11.5) / 30.0
            denom = math.sin(math.radians(30.0)) + ray_y * math.cos(math.radians(30.0))
            depth.append(int(min(65535, 600.0 / denom)) if denom > 0.05 else 0)
    write("fuzz_floor_calibration", "depth_floor", header + struct.pack("<%dH" % len(depth), *depth))


if __name__ == "__main__":
    main()
