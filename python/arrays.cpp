// Poses as NumPy arrays and back: the one place that lays PairLab's poses out for Python.
// Positions are metres in camera space, float32 as the study stores them, so a value equals the
// CSV export's bit for bit; a joint that is not tracked has NaN coordinates (the study keeps no
// position for it) and state 0.
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "python/bindings.h"

namespace pairlab::python {
namespace {

struct FramesArrays {
  std::string layout;
  std::vector<std::string> joints;
  py::array_t<int> index;
  py::array_t<double> time_s;
  py::array_t<long long> host_time_us;
  py::array_t<float> a, b;
  py::array_t<std::uint8_t> a_state, b_state;
};

JointState state_from(int value, const std::string& what, int joint) {
  if (value < 0 || value > 2) {
    throw py::value_error(what + ": joint " + std::to_string(joint) + " has state " +
                          std::to_string(value) +
                          " (states are 0 not tracked, 1 inferred, 2 tracked)");
  }
  return static_cast<JointState>(value);
}

}  // namespace

py::array_t<float> positions_of(const std::vector<const Pose*>& poses, int joints) {
  py::array_t<float> out(
      {static_cast<py::ssize_t>(poses.size()), py::ssize_t{joints}, py::ssize_t{3}});
  auto view = out.mutable_unchecked<3>();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t f = 0; f < poses.size(); ++f) {
    const Pose& pose = *poses[f];
    for (int j = 0; j < joints; ++j) {
      for (int c = 0; c < 3; ++c) {
        view(f, j, c) = pose.known(j) ? pose.position(c, j) : nan;
      }
    }
  }
  return out;
}

py::array_t<std::uint8_t> states_of(const std::vector<const Pose*>& poses, int joints) {
  py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t{joints}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t f = 0; f < poses.size(); ++f) {
    for (int j = 0; j < joints; ++j) view(f, j) = static_cast<std::uint8_t>(poses[f]->state[j]);
  }
  return out;
}

py::object frames_object(const std::vector<Frame>& frames, const Layout& layout) {
  FramesArrays out;
  out.layout = layout.name;
  out.joints = layout.joints;
  const auto n = static_cast<py::ssize_t>(frames.size());
  out.index = py::array_t<int>(n);
  out.time_s = py::array_t<double>(n);
  out.host_time_us = py::array_t<long long>(n);
  std::vector<const Pose*> a, b;
  for (py::ssize_t f = 0; f < n; ++f) {
    out.index.mutable_at(f) = frames[f].index;
    out.time_s.mutable_at(f) = frames[f].time_s;
    out.host_time_us.mutable_at(f) = frames[f].host_time_us;
    a.push_back(&frames[f].a);
    b.push_back(&frames[f].b);
  }
  out.a = positions_of(a, layout.joint_count());
  out.b = positions_of(b, layout.joint_count());
  out.a_state = states_of(a, layout.joint_count());
  out.b_state = states_of(b, layout.joint_count());
  return py::cast(std::move(out));
}

Pose pose_from(const py::handle& position, const py::handle& state, const Layout& layout,
               const std::string& what) {
  const int joints = layout.joint_count();
  const auto array =
      py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(position);
  if (!array || array.ndim() != 2 || array.shape(0) != joints || array.shape(1) != 3) {
    throw py::value_error(what + ": a pose of layout " + layout.name + " is an array [" +
                          std::to_string(joints) + ", 3] in metres");
  }
  Pose pose(joints);
  if (state.is_none()) {
    std::fill(pose.state.begin(), pose.state.end(), JointState::Tracked);
  } else {
    const auto states = py::array_t<int, py::array::c_style | py::array::forcecast>::ensure(state);
    if (!states || states.ndim() != 1 || states.shape(0) != joints) {
      throw py::value_error(what + ": joint states of layout " + layout.name + " are an array [" +
                            std::to_string(joints) + "]");
    }
    for (int j = 0; j < joints; ++j) pose.state[j] = state_from(states.at(j), what, j);
  }
  const auto view = array.unchecked<2>();
  for (int j = 0; j < joints; ++j) {
    if (!pose.known(j)) continue;  // the study keeps no position for it either
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(view(j, c))) {
        throw py::value_error(what + ": joint " + layout.joints[j] +
                              " is known but its position is not a finite number");
      }
      pose.position(c, j) = view(j, c);
    }
  }
  return pose;
}

void bind_frames(py::module_& m) {
  py::class_<FramesArrays>(m, "Frames",
                           "Frames of a take: a and b [frames, joints, 3] float32 metres (NaN "
                           "where not tracked), a_state and b_state [frames, joints] uint8 "
                           "(0 not tracked, 1 inferred, 2 tracked), index, time_s, host_time_us.")
      .def_readonly("layout", &FramesArrays::layout)
      .def_readonly("joints", &FramesArrays::joints)
      .def_readonly("index", &FramesArrays::index)
      .def_readonly("time_s", &FramesArrays::time_s)
      .def_readonly("host_time_us", &FramesArrays::host_time_us)
      .def_readonly("a", &FramesArrays::a)
      .def_readonly("b", &FramesArrays::b)
      .def_readonly("a_state", &FramesArrays::a_state)
      .def_readonly("b_state", &FramesArrays::b_state)
      .def("__len__", [](const FramesArrays& f) { return f.index.size(); });
}

}  // namespace pairlab::python
