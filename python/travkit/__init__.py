"""travkit: 2.5D indoor mapping for low-cost robots, from Python.

The C++ library's blocks with numpy arrays in and out:

    import numpy as np, travkit
    params = travkit.pff.PffParams.with_sensor_height(0.45)   # h_f [m]
    params.robot_height_m = 0.40                              # h_r [m]
    scan = travkit.pff.Filter(params).process(points)         # points: (N, 3) float32 [m]
    scan.ranges                                               # float32 numpy array [m]

Invalid parameters and malformed input raise travkit.Error (a ValueError)
with the library's message; wrong array shapes and dtypes raise TypeError.
"""
import sys as _sys

from ._travkit import (  # noqa: F401  (the package's public names)
    Error,
    LaserScan,
    Pose2,
    RangeReading,
    __version__,
    exploration,
    floors,
    io,
    localization,
    make_pose,
    mapping,
    pff,
    planar,
    roll_pitch_yaw,
    sensors,
    sim,
    wrap_to_pi,
)

# The blocks are submodules of the extension; registering them lets
# `import travkit.pff` and `from travkit.mapping import OccupancyGrid` work.
for _name in ("pff", "sensors", "mapping", "floors", "exploration", "localization", "io", "sim"):
    _sys.modules[__name__ + "." + _name] = globals()[_name]
del _name

__all__ = [
    "Error", "LaserScan", "Pose2", "RangeReading", "__version__", "make_pose", "planar", "roll_pitch_yaw",
    "wrap_to_pi", "pff", "sensors", "mapping", "floors", "exploration", "localization", "io", "sim",
]
