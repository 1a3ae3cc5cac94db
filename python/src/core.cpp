// SPDX-License-Identifier: BSD-3-Clause
// Core vocabulary at the top of the package: LaserScan, Pose2, pose
// matrices; and the numpy readers every block uses.
#include <cmath>
#include <string>

#include "common.hpp"
#include "travkit/core/angles.hpp"
#include "travkit/core/grid.hpp"
#include "travkit/core/laser_scan.hpp"
#include "travkit/core/range_reading.hpp"

namespace travkit_python {

namespace {

std::string shape_text(const py::array& a) {
  std::string text = "(";
  for (py::ssize_t k = 0; k < a.ndim(); ++k) text += (k ? ", " : "") + std::to_string(a.shape(k));
  return text + (a.ndim() == 1 ? ",)" : ")");
}

/// The byte offset of field `name` in a structured dtype, and its type.
std::pair<py::ssize_t, py::dtype> struct_field(const py::dtype& dtype, const char* name, const char* who) {
  const py::dict fields = dtype.attr("fields");
  if (!fields.contains(name)) {
    throw py::type_error(std::string(who) + ": a structured array needs fields x, y and z; it has " +
                         text_of(dtype.attr("names")));
  }
  const py::tuple field = fields[name];
  return {field[1].cast<py::ssize_t>(), field[0].cast<py::dtype>()};
}

}  // namespace

CloudArg cloud_from_numpy(const py::handle& points, const char* who) {
  if (!py::isinstance<py::array>(points)) {
    throw py::type_error(std::string(who) + ": points must be a numpy array of shape (N, 3) or a structured array "
                         "with x, y, z fields, got " + text_of(py::type::of(points).attr("__name__")));
  }
  CloudArg arg;
  arg.array = py::reinterpret_borrow<py::array>(points);
  const py::array& a = arg.array;
  const py::dtype dtype = a.dtype();
  const auto* base = static_cast<const char*>(a.data());
  const bool is_float = dtype.is(py::dtype::of<float>()), is_double = dtype.is(py::dtype::of<double>());

  if (dtype.attr("fields").is_none()) {
    if (!is_float && !is_double) {
      throw py::type_error(std::string(who) + ": points must be float32 or float64, got " + text_of(dtype));
    }
    if (a.ndim() != 2 || a.shape(1) < 3) {
      throw py::type_error(std::string(who) + ": points must have shape (N, 3) or (N, >= 3) with x, y, z in the first "
                           "three columns, got shape " + shape_text(a));
    }
    const auto n = static_cast<std::size_t>(a.shape(0));
    const py::ssize_t item = dtype.itemsize();
    const bool packed = a.shape(1) == 3 && a.strides(0) == 3 * item && a.strides(1) == item;
    const py::ssize_t column = a.strides(1);
    if (is_float) {
      arg.strided_float = {base, n, a.strides(0), 0, column, 2 * column};
      arg.kind = packed ? CloudArg::Kind::kPackedFloat : CloudArg::Kind::kStridedFloat;
    } else {
      arg.strided_double = {base, n, a.strides(0), 0, column, 2 * column};
      arg.kind = packed ? CloudArg::Kind::kPackedDouble : CloudArg::Kind::kStridedDouble;
    }
    return arg;
  }

  // Structured: (N,) or an organised (H, W) cloud, read row-major.
  if (a.ndim() != 1 && a.ndim() != 2) {
    throw py::type_error(std::string(who) + ": a structured cloud must have shape (N,) or (H, W), got " + shape_text(a));
  }
  if (a.ndim() == 2 && a.shape(1) > 0 && a.strides(0) != a.shape(1) * a.strides(1)) {
    throw py::type_error(std::string(who) + ": an (H, W) structured cloud must have contiguous rows; "
                         "pass numpy.ascontiguousarray(points)");
  }
  const auto [x_offset, x_type] = struct_field(dtype, "x", who);
  const auto [y_offset, y_type] = struct_field(dtype, "y", who);
  const auto [z_offset, z_type] = struct_field(dtype, "z", who);
  const bool all_float = x_type.is(py::dtype::of<float>()) && y_type.is(py::dtype::of<float>()) &&
                         z_type.is(py::dtype::of<float>());
  const bool all_double = x_type.is(py::dtype::of<double>()) && y_type.is(py::dtype::of<double>()) &&
                          z_type.is(py::dtype::of<double>());
  if (!all_float && !all_double) {
    throw py::type_error(std::string(who) + ": fields x, y, z must all be float32 or all float64 in native byte "
                         "order, got " + text_of(x_type) + ", " + text_of(y_type) + ", " +
                         text_of(z_type));
  }
  const auto n = static_cast<std::size_t>(a.size());
  const py::ssize_t stride = a.strides(a.ndim() - 1);
  if (all_float) {
    arg.strided_float = {base, n, stride, x_offset, y_offset, z_offset};
    arg.kind = CloudArg::Kind::kStridedFloat;
  } else {
    arg.strided_double = {base, n, stride, x_offset, y_offset, z_offset};
    arg.kind = CloudArg::Kind::kStridedDouble;
  }
  return arg;
}

std::string repr_value(const py::object& value) {
  if (py::isinstance<py::array>(value)) return py::repr(value.attr("tolist")()).cast<std::string>();
  if (py::hasattr(py::type::of(value), "__members__")) return text_of(value);  // a pybind11 enum
  if (py::isinstance<py::float_>(value)) {
    // Every float32 field arrives here as a double; when the float32 of the
    // value is the value, its shortest float32 digits are what was typed.
    const double v = value.cast<double>();
    if (double(float(v)) == v || std::isnan(v)) {
      const py::object shortest = py::module_::import("numpy").attr("float32")(v).attr("__str__")();
      return py::repr(py::module_::import("builtins").attr("float")(shortest)).cast<std::string>();
    }
  }
  return py::repr(value).cast<std::string>();
}

travkit::PointCloud2Layout layout_of_structured(const py::array& points, const char* who) {
  const py::dtype dtype = points.dtype();
  if (dtype.attr("fields").is_none() || points.ndim() != 1) {
    throw py::type_error(std::string(who) + ": reading a named field (intensity_field) needs a one-dimensional "
                         "structured array, such as travkit.io.read_pcd returns");
  }
  if (points.shape(0) > 1 && points.strides(0) != dtype.itemsize()) {
    throw py::type_error(std::string(who) + ": the records must be contiguous; pass numpy.ascontiguousarray(points)");
  }
  travkit::PointCloud2Layout layout;
  layout.width = static_cast<std::uint32_t>(points.shape(0));
  layout.point_step = static_cast<std::uint32_t>(dtype.itemsize());
  layout.row_step = layout.point_step * layout.width;
  const py::dict fields = dtype.attr("fields");
  for (const auto& item : fields) {
    const py::tuple field = item.second.cast<py::tuple>();
    py::dtype type = field[0].cast<py::dtype>();
    std::uint32_t count = 1;
    if (type.attr("subdtype").is_none() == false) {
      const py::tuple sub = type.attr("subdtype");
      count = static_cast<std::uint32_t>(py::module_::import("math").attr("prod")(sub[1]).cast<std::size_t>());
      type = sub[0].cast<py::dtype>();
    }
    const char kind = type.kind();
    const auto size = type.itemsize();
    const char order = type.attr("byteorder").cast<std::string>()[0];
    if (order == '>' || !(kind == 'f' || kind == 'i' || kind == 'u')) continue;  // not readable as a PointField
    std::uint8_t code = 0;
    if (kind == 'f') code = size == 4 ? 7 : size == 8 ? 8 : 0;
    if (kind == 'i') code = size == 1 ? 1 : size == 2 ? 3 : size == 4 ? 5 : 0;
    if (kind == 'u') code = size == 1 ? 2 : size == 2 ? 4 : size == 4 ? 6 : 0;
    if (code == 0) continue;
    layout.fields.push_back({item.first.cast<std::string>(), field[1].cast<std::uint32_t>(), code, count});
  }
  return layout;
}

ArrayGrid array_grid(const py::handle& occupancy, double resolution_m, const travkit::Pose2& origin, const char* who) {
  const py::array a = py::array::ensure(occupancy);
  if (!a || a.ndim() != 2 || a.dtype().kind() != 'f') {
    throw py::type_error(std::string(who) + ": an occupancy array must be a 2D float array (height, width) of "
                         "P(occupied), NaN for unknown");
  }
  ArrayGrid grid{py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a), resolution_m, origin};
  travkit::check_grid(grid, who);
  return grid;
}

Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows_of(const py::handle& values, long columns,
                                                                              const char* who, const char* what) {
  const py::array a = py::array::ensure(values);
  if (!a || a.ndim() != 2 || a.shape(1) != columns) {
    throw py::type_error(std::string(who) + ": " + what + " must be an array of shape (N, " + std::to_string(columns) +
                         ")" + (a ? ", got shape " + shape_text(a) : std::string()));
  }
  if (a.dtype().kind() != 'f' && a.dtype().kind() != 'i' && a.dtype().kind() != 'u') {
    throw py::type_error(std::string(who) + ": " + what + " must be numeric, got " + text_of(a.dtype()));
  }
  return a.cast<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>();
}

travkit::Pose3d pose3_from_matrix(const Eigen::Matrix4d& matrix, const char* who) {
  if (!(matrix.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)) && matrix(3, 3) == 1.0)) {
    travkit::detail::throw_error(who, ": a pose must be a 4 x 4 homogeneous matrix with last row (0, 0, 0, 1)");
  }
  travkit::Pose3d pose;
  pose.matrix() = matrix;
  return pose;
}

void bind_core(py::module_& m) {
  using travkit::LaserScan;
  using travkit::Pose2;

  py::class_<Pose2>(m, "Pose2", "A planar pose: x, y [m] and yaw [rad], counter-clockwise from +x (REP-103).")
      .def(py::init<>())
      .def(py::init([](double x, double y, double yaw) { return Pose2{x, y, yaw}; }), py::arg("x"), py::arg("y"),
           py::arg("yaw") = 0.0)
      .def(py::init([](const py::tuple& t) {
             if (t.size() != 3) throw py::type_error("Pose2: a tuple must hold (x [m], y [m], yaw [rad])");
             return Pose2{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>()};
           }),
           py::arg("xyyaw"))
      .def_readwrite("x", &Pose2::x, "[m]")
      .def_readwrite("y", &Pose2::y, "[m]")
      .def_readwrite("yaw", &Pose2::yaw, "[rad]")
      .def("__mul__", &Pose2::operator*, "this * other: `other` expressed in this pose's frame, moved to the parent.")
      .def("inverse", &Pose2::inverse)
      .def("transform", &Pose2::transform, py::arg("point"), "A point [m] in this pose's frame moved to the parent frame.")
      .def("to_pose3", [](const Pose2& p, double z) { return p.to_pose3(z).matrix(); }, py::arg("z") = 0.0,
           "The same pose as a 4 x 4 matrix at height z [m].")
      .def("__iter__", [](const Pose2& p) { return py::iter(py::make_tuple(p.x, p.y, p.yaw)); })
      .def("__eq__", [](const Pose2& a, const Pose2& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; })
      .def("__repr__", [](const Pose2& p) {
        return "Pose2(x=" + std::string(py::repr(py::float_(p.x))) + ", y=" + std::string(py::repr(py::float_(p.y))) +
               ", yaw=" + std::string(py::repr(py::float_(p.yaw))) + ")";
      });
  py::implicitly_convertible<py::tuple, Pose2>();

  m.def("make_pose",
        [](double x, double y, double z, double roll, double pitch, double yaw) {
          return travkit::make_pose(x, y, z, roll, pitch, yaw).matrix();
        },
        py::arg("x"), py::arg("y"), py::arg("z"), py::arg("roll") = 0.0, py::arg("pitch") = 0.0, py::arg("yaw") = 0.0,
        "T_parent_child as a 4 x 4 matrix from a translation [m] and roll, pitch, yaw [rad] "
        "(R = Rz(yaw) Ry(pitch) Rx(roll)).");
  m.def("roll_pitch_yaw", [](const Eigen::Matrix4d& T) { return travkit::roll_pitch_yaw(T.topLeftCorner<3, 3>()); },
        py::arg("T"), "Roll, pitch, yaw [rad] of a 4 x 4 pose's rotation; pitch in [-pi/2, pi/2].");
  m.def("planar", [](const Eigen::Matrix4d& T) { return travkit::planar(pose3_from_matrix(T, "planar")); }, py::arg("T"),
        "The planar projection (x, y, heading of the x axis) of a 4 x 4 pose, as a Pose2.");
  m.def("wrap_to_pi", [](double a) { return travkit::wrap_to_pi(a); }, py::arg("angle_rad"), "The angle in [-pi, pi).");

  py::enum_<travkit::RangeReading>(m, "RangeReading", "What one range says, by the one hit rule of travkit.")
      .value("HIT", travkit::RangeReading::kHit)
      .value("NO_RETURN", travkit::RangeReading::kNoReturn)
      .value("TOO_CLOSE", travkit::RangeReading::kTooClose)
      .value("INVALID", travkit::RangeReading::kInvalid);

  py::class_<LaserScan>(m, "LaserScan",
                        "A planar scan with the fields of sensor_msgs/LaserScan. Beam i points at angle_min + i * "
                        "angle_increment [rad]; ranges [m] follow REP-117 (+inf: no return, NaN: invalid).")
      .def(py::init<>())
      .def_readwrite("stamp", &LaserScan::stamp, "[s] acquisition time of the first beam")
      .def_readwrite("angle_min", &LaserScan::angle_min, "[rad]")
      .def_readwrite("angle_max", &LaserScan::angle_max, "[rad] angle of the last beam")
      .def_readwrite("angle_increment", &LaserScan::angle_increment, "[rad]")
      .def_readwrite("time_increment", &LaserScan::time_increment, "[s] between beams")
      .def_readwrite("scan_time", &LaserScan::scan_time, "[s] between scans")
      .def_readwrite("range_min", &LaserScan::range_min, "[m]")
      .def_readwrite("range_max", &LaserScan::range_max, "[m]")
      .def_property(
          "ranges",
          [](py::object self) {
            auto& scan = self.cast<LaserScan&>();
            return view_of(scan.ranges.data(), {py::ssize_t(scan.ranges.size())}, self, true);
          },
          [](LaserScan& scan, const py::array_t<float, py::array::c_style | py::array::forcecast>& r) {
            if (r.ndim() != 1) throw py::type_error("LaserScan.ranges must be one-dimensional");
            scan.ranges.assign(r.data(), r.data() + r.size());
          },
          "[m] float32 numpy view of the ranges (writes go to the scan); assigning copies")
      .def_property(
          "intensities",
          [](py::object self) {
            auto& scan = self.cast<LaserScan&>();
            return view_of(scan.intensities.data(), {py::ssize_t(scan.intensities.size())}, self, true);
          },
          [](LaserScan& scan, const py::array_t<float, py::array::c_style | py::array::forcecast>& v) {
            if (v.ndim() != 1) throw py::type_error("LaserScan.intensities must be one-dimensional");
            scan.intensities.assign(v.data(), v.data() + v.size());
          },
          "float32 numpy view: empty, or one per range")
      .def("__len__", &LaserScan::size)
      .def("angles",
           [](const LaserScan& scan) {
             std::vector<float> a(scan.size());
             for (std::size_t i = 0; i < a.size(); ++i) a[i] = scan.angle(i);
             return array_from_vector(std::move(a), {py::ssize_t(scan.size())});
           },
           "[rad] float32 angle of every beam, computed as LaserScan::angle does")
      .def("hits",
           [](const LaserScan& scan) {
             py::array_t<bool> mask(py::ssize_t(scan.size()));
             bool* out = mask.mutable_data();
             for (std::size_t i = 0; i < scan.size(); ++i) out[i] = scan.is_hit(scan.ranges[i]);
             return mask;
           },
           "bool mask of the beams that are hits: range_min <= r < range_max")
      .def("is_hit", &LaserScan::is_hit, py::arg("r"), "True when range r [m] is a hit under this scan's limits")
      .def("reading", &LaserScan::reading, py::arg("r"), "What range r [m] says (RangeReading)")
      .def("beam_index", &LaserScan::beam_index, py::arg("angle_rad"),
           "Index of the beam whose interval holds the angle, or None outside the scan")
      .def("check_header", [](const LaserScan& s) { s.check_header("LaserScan"); },
           "Raises travkit.Error when the header is unusable (limits, angles, stamp, intensities)")
      .def("__repr__", [](const LaserScan& s) {
        return "LaserScan(" + std::to_string(s.size()) + " beams, angle_min=" +
               std::string(py::repr(py::float_(s.angle_min))) + ", angle_increment=" +
               std::string(py::repr(py::float_(s.angle_increment))) + ", stamp=" +
               std::string(py::repr(py::float_(s.stamp))) + ")";
      });
}

}  // namespace travkit_python
