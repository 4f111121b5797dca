// The pieces of `import pairlab`, each bound in its own file; module.cpp puts them together.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <mutex>
#include <string>
#include <vector>

#include "dataset/layout.h"
#include "dataset/pose.h"
#include "dataset/study.h"

namespace pairlab::python {

namespace py = pybind11;

// One study connection, opened read-only. A Study is one connection for one thread at a time:
// the lock keeps two Python threads (the GIL is let go while frames are read) off it at once.
struct OpenStudy {
  std::string location;
  Study study;
  std::mutex lock;
};

// Runs `work` on the study without the GIL (other Python threads go on) and under the
// connection's lock. The GIL is taken back only after the lock is let go, and `work` never
// touches Python, so two threads can never wait on each other.
template <class Work>
auto unlocked(OpenStudy& open, Work&& work) {
  py::gil_scoped_release no_gil;
  std::lock_guard<std::mutex> hold(open.lock);
  return work(open.study);
}

// PairLab's errors as Python exceptions (pairlab.Error and its kinds), with PairLab's messages.
void bind_errors(py::module_& m);
// Participants, takes, splits, runs, annotations... as read-only Python objects.
void bind_records(py::module_& m);
// pairlab.Frames: a take's (or a training clip's) frames as NumPy arrays.
void bind_frames(py::module_& m);
// pairlab.open() and what a study gives: records, frames, the training set.
void bind_study(py::module_& m);
// A stored model's generator, stepped one pose at a time.
void bind_generator(py::module_& m);

// The generator of the study's stored model `model` (a pairlab.Generator).
py::object generator_of(OpenStudy& open, Id model);

// The take named by a key (str) or an id (int); ValueError naming the study when there is none.
Take find_take(OpenStudy& open, const py::object& key_or_id);

// One person's poses as [frames, joints, 3] float32 metres (NaN where a joint is not tracked)
// and [frames, joints] uint8 joint states (0 not tracked, 1 inferred, 2 tracked).
py::array_t<float> positions_of(const std::vector<const Pose*>& poses, int joints);
py::array_t<std::uint8_t> states_of(const std::vector<const Pose*>& poses, int joints);
// A take's frames as a pairlab.Frames object.
py::object frames_object(const std::vector<Frame>& frames, const Layout& layout);
// A [joints, 3] array (and optional [joints] states, tracked where not given) as a Pose of the
// layout; ValueError naming `what` for a wrong shape, a bad state or a non-finite known joint.
Pose pose_from(const py::handle& position, const py::handle& state, const Layout& layout,
               const std::string& what);

}  // namespace pairlab::python
