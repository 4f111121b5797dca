// The study's records as read-only Python objects. Codes are the ones the CLI and the CSV use
// ("RR", "high", "complete", "L"), None where the study leaves a value open.
#include <pybind11/stl.h>

#include "annotate/training_set.h"
#include "python/bindings.h"

namespace pairlab::python {
namespace {

template <class T>
py::object code_or_none(const std::optional<T>& value, std::string (*code)(T)) {
  return value ? py::cast(code(*value)) : py::none();
}

py::object hand_or_none(const std::optional<Hand>& hand) {
  return hand ? py::cast(std::string(1, hand_code(*hand))) : py::none();
}

// "<pairlab.Take 12 'P01-P02-RR-high-r1-t1'>": enough to tell records apart in a notebook.
template <class T>
std::string shown(const char* kind, const T& record, const std::string& name) {
  return std::string("<pairlab.") + kind + " " + std::to_string(record.id) + " '" + name + "'>";
}

void bind_people(py::module_& m) {
  py::class_<Participant>(m, "Participant", "A person of the study, by pseudonymous code.")
      .def_readonly("id", &Participant::id)
      .def_readonly("code", &Participant::code)
      .def_readonly("height_m", &Participant::height_m)
      .def_property_readonly(
          "handedness",
          [](const Participant& p) { return std::string(1, handedness_code(p.handedness)); })
      .def_readonly("consent_date", &Participant::consent_date)
      .def_readonly("note", &Participant::note)
      .def("__repr__", [](const Participant& p) { return shown("Participant", p, p.code); });
}

void bind_takes(py::module_& m) {
  py::class_<Take>(m, "Take", "A recorded (or imported, simulated, generated) take.")
      .def_readonly("id", &Take::id)
      .def_readonly("key", &Take::key)
      .def_readonly("participant_a", &Take::participant_a)
      .def_readonly("participant_b", &Take::participant_b)
      .def_property_readonly(
          "hands", [](const Take& t) { return t.hands ? py::cast(t.hands->code()) : py::none(); })
      .def_property_readonly("height",
                             [](const Take& t) { return code_or_none(t.height, height_code); })
      .def_readonly("fps", &Take::fps)
      .def_readonly("layout", &Take::layout)
      .def_property_readonly("source", [](const Take& t) { return take_source_code(t.source); })
      .def_readonly("source_detail", &Take::source_detail)
      .def_property_readonly("status", [](const Take& t) { return take_status_code(t.status); })
      .def_readonly("started_at", &Take::started_at)
      .def_readonly("plan_cell", &Take::plan_cell_id)
      .def_readonly("generated_from_take", &Take::generated_from_take)
      .def_readonly("generated_by_model", &Take::generated_by_model)
      .def_readonly("frame_count", &Take::frame_count)
      .def("__repr__", [](const Take& t) { return shown("Take", t, t.key); });
}

void bind_annotations(py::module_& m) {
  py::class_<Annotation>(m, "Annotation", "One saved version of an annotator's labels of a take.")
      .def_readonly("id", &Annotation::id)
      .def_readonly("take", &Annotation::take_id)
      .def_readonly("annotator", &Annotation::annotator)
      .def_readonly("version", &Annotation::version)
      .def_readonly("contact_frame", &Annotation::contact_frame)
      .def_property_readonly("hand_a", [](const Annotation& a) { return hand_or_none(a.hand_a); })
      .def_property_readonly("hand_b", [](const Annotation& a) { return hand_or_none(a.hand_b); })
      .def_readonly("trim_start", &Annotation::trim_start)
      .def_readonly("trim_end", &Annotation::trim_end)
      .def_readonly("flags", &Annotation::flags)
      .def_readonly("accepted", &Annotation::accepted)
      .def_readonly("adjudicated", &Annotation::adjudicated)
      .def_readonly("confidence", &Annotation::confidence)
      .def_readonly("note", &Annotation::note)
      .def_readonly("created_at", &Annotation::created_at)
      .def("__repr__", [](const Annotation& a) {
        return shown("Annotation", a, a.annotator + " v" + std::to_string(a.version));
      });
}

void bind_training(py::module_& m) {
  py::class_<Split>(m, "Split", "Training and test takes (ids), as `pairlab split` made them.")
      .def_readonly("id", &Split::id)
      .def_readonly("name", &Split::name)
      .def_property_readonly("kind", [](const Split& s) { return split_kind_code(s.kind); })
      .def_readonly("seed", &Split::seed)
      .def_readonly("test_fraction", &Split::test_fraction)
      .def_readonly("created_at", &Split::created_at)
      .def_readonly("train", &Split::train)
      .def_readonly("test", &Split::test)
      .def("__repr__", [](const Split& s) { return shown("Split", s, s.name); });

  py::class_<TrainingRun>(m, "Run", "A training run of a method on a split.")
      .def_readonly("id", &TrainingRun::id)
      .def_readonly("split", &TrainingRun::split_id)
      .def_readonly("method", &TrainingRun::method)
      .def_readonly("hyperparameters", &TrainingRun::hyperparameters)
      .def_readonly("seed", &TrainingRun::seed)
      .def_property_readonly("status",
                             [](const TrainingRun& r) { return run_status_code(r.status); })
      .def_readonly("started_at", &TrainingRun::started_at)
      .def_readonly("finished_at", &TrainingRun::finished_at)
      .def_readonly("seconds", &TrainingRun::seconds)
      .def_readonly("code_version", &TrainingRun::code_version)
      .def("__repr__", [](const TrainingRun& r) { return shown("Run", r, r.method); });

  py::class_<Metric>(m, "Metric", "A run's metric on one test take (take None: the mean).")
      .def_readonly("run", &Metric::run_id)
      .def_readonly("take", &Metric::take_id)
      .def_readonly("name", &Metric::name)
      .def_readonly("variant", &Metric::variant)
      .def_readonly("value", &Metric::value)
      .def("__repr__", [](const Metric& x) {
        return "<pairlab.Metric " + x.name + " " + x.variant + " = " + std::to_string(x.value) +
               ">";
      });

  py::class_<annotate::SkippedTake>(m, "SkippedTake",
                                    "A take the training set leaves out, and why.")
      .def_readonly("take", &annotate::SkippedTake::take_id)
      .def_readonly("key", &annotate::SkippedTake::take_key)
      .def_readonly("reason", &annotate::SkippedTake::reason)
      .def("__repr__", [](const annotate::SkippedTake& s) {
        return "<pairlab.SkippedTake '" + s.take_key + "': " + s.reason + ">";
      });
}

}  // namespace

void bind_records(py::module_& m) {
  py::class_<StudyInfo>(m, "StudyInfo", "The study's name, sensor stand and schema version.")
      .def_readonly("name", &StudyInfo::name)
      .def_readonly("sensor_height_m", &StudyInfo::sensor_height_m)
      .def_readonly("sensor_distance_m", &StudyInfo::sensor_distance_m)
      .def_readonly("created_at", &StudyInfo::created_at)
      .def_readonly("schema_version", &StudyInfo::schema_version);
  bind_people(m);
  bind_takes(m);
  bind_annotations(m);
  bind_training(m);
}

}  // namespace pairlab::python
