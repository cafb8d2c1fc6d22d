#include "python/observation.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <limits>
#include <stdexcept>

#include "exploration/safety.h"
#include "robot/kinematics.h"

namespace py = pybind11;

namespace sfnn::python {
namespace {

py::array_t<double> matrix(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto v = a.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) v(r, c) = m(r, c);
  }
  return a;
}

py::object point_or_none(const std::optional<Vec3>& p) {
  if (!p) return py::none();
  return py::cast(std::vector<double>{p->x(), p->y(), p->z()});
}

}  // namespace

RobotView view_of(const exploration::Knowledge& k) {
  if (!k.image || !k.found) throw std::logic_error("a Python strategy needs the step's last scan");
  const robot::JointVector& q = k.path.back();
  return RobotView{*k.image,
                   k.planes,
                   k.map,
                   *k.found,
                   k.manhole_centre,
                   q,
                   robot::camera_pose(k.model, k.X_WB, q),
                   k.scans};
}

py::dict observation_dict(const RobotView& view) {
  const sensor::DepthImage& image = view.image;
  const py::ssize_t h = image.height(), w = image.width();
  py::array_t<std::uint16_t> depth({h, w});
  py::array_t<float> depth_m({h, w});
  std::uint16_t* mm = depth.mutable_data();
  float* m = depth_m.mutable_data();
  for (std::size_t i = 0; i < image.depth.size(); ++i) {
    m[i] = image.depth[i];
    mm[i] = sensor::depth_mm(image.depth[i]);
  }
  Eigen::MatrixXd planes(static_cast<Eigen::Index>(view.planes.size()), 7);
  for (std::size_t i = 0; i < view.planes.size(); ++i) {
    const perception::Plane& p = view.planes[i];
    planes.row(static_cast<Eigen::Index>(i)) << p.point.x(), p.point.y(), p.point.z(), p.normal.x(),
        p.normal.y(), p.normal.z(), p.area;
  }
  py::dict detection;
  detection["tunnel"] = detection::to_string(view.found.tunnel.status);
  detection["tunnel_reason"] = view.found.tunnel.reason;
  detection["manhole"] = detection::to_string(view.found.manhole.status);
  detection["manhole_reason"] = view.found.manhole.reason;
  detection["p_mc"] = point_or_none(view.manhole_centre);
  const auto counts = view.map.counts();
  py::dict map;
  map["unknown"] = counts[0];
  map["free"] = counts[1];
  map["occupied"] = counts[2];
  py::dict obs;
  obs["depth"] = depth;
  obs["depth_m"] = depth_m;
  obs["planes"] = matrix(planes);
  obs["camera_pose"] = matrix(view.X_WC.matrix());
  obs["q_deg"] = robot::q_to_degrees(view.q);
  obs["detection"] = detection;
  obs["map"] = map;
  obs["scans"] = view.scans;
  return obs;
}

ObjectiveScores::ObjectiveScores(const exploration::ObjectiveParams& params) {
  for (const std::string& name : exploration::objective_names()) {
    objectives_[name] = exploration::make_objective(name, params);
  }
}

py::dict ObjectiveScores::of(const robot::CameraRay& camera,
                             const exploration::ObjectiveInput& input) const {
  py::dict scores;
  for (const auto& [name, objective] : objectives_) {
    scores[name.c_str()] = objective->score(camera, input);
  }
  return scores;
}

py::list candidate_list(const std::vector<exploration::Candidate>& candidates,
                        const robot::RobotModel& model, const Pose& X_WB,
                        const exploration::ObjectiveInput& input, const ObjectiveScores& scores) {
  py::list out;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const exploration::Candidate& c = candidates[i];
    const bool safe = c.verdict == exploration::Verdict::kSafe;
    py::dict d;
    d["index"] = i;
    d["joint"] = c.joint + 1;
    d["sign"] = c.sign;
    d["q_deg"] = robot::q_to_degrees(c.q);
    d["verdict"] = exploration::to_string(c.verdict);
    d["reason"] = exploration::reason(c.verdict);
    d["safe"] = safe;
    d["objective"] = c.objective;  // the scenario's objective
    d["scores"] = safe ? scores.of(robot::camera_ray(robot::camera_pose(model, X_WB, c.q)), input)
                       : py::dict();
    d["gain"] = c.gain;  // NN's information gain, NaN where no choice needed it
    out.append(d);
  }
  return out;
}

std::optional<long long> index_value(py::handle value) {
  // numpy's bool still converts (with a DeprecationWarning), but True is no neighbour's index.
  if (PyBool_Check(value.ptr()) ||
      py::isinstance(value, py::module_::import("numpy").attr("bool_"))) {
    return std::nullopt;
  }
  PyObject* index = PyNumber_Index(value.ptr());
  if (index == nullptr) {
    PyErr_Clear();
    return std::nullopt;
  }
  int overflow = 0;
  const long long i = PyLong_AsLongLongAndOverflow(index, &overflow);
  Py_DECREF(index);
  if (overflow != 0) {
    return overflow > 0 ? std::numeric_limits<long long>::max()
                        : std::numeric_limits<long long>::min();
  }
  return i;
}

}  // namespace sfnn::python
