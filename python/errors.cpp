// PairLab's errors in Python: every message is the one the `pairlab` command prints after
// "pairlab: ", so a notebook and a terminal read the same words.
//
//   pairlab.Error           everything PairLab refuses, and the disk, the server or the device
//                           that failed (Exception as the base)
//   pairlab.StudyError      the study: missing, damaged, newer, not a study, an unknown record
//   pairlab.ModelFileError  a stored model that cannot be read
//   pairlab.InputError      a value PairLab refuses (a label policy, a take key); also ValueError
//
// A study's or a model file's error has its class; any other is given one by its kind
// (dataset/errors.h). A bug in PairLab is none of them: Python's RuntimeError, with its words.
#include "dataset/errors.h"

#include <exception>

#include "python/bindings.h"
#include "trainer/model_file.h"

namespace pairlab::python {
namespace {

// Created once when the module loads and kept for the life of the interpreter.
PyObject* g_error = nullptr;
PyObject* g_study_error = nullptr;
PyObject* g_model_file_error = nullptr;
PyObject* g_input_error = nullptr;

PyObject* new_error(py::module_& m, const char* name, PyObject* bases, const char* doc) {
  const std::string qualified = std::string("pairlab.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module holds a reference of its own
  return type;
}

}  // namespace

void bind_errors(py::module_& m) {
  g_error = new_error(m, "Error", PyExc_Exception, "An input or a study PairLab refuses.");
  g_study_error =
      new_error(m, "StudyError", g_error, "A study that cannot be read, or a record not in it.");
  g_model_file_error =
      new_error(m, "ModelFileError", g_error, "A stored model that cannot be read.");
  py::tuple input_bases = py::make_tuple(py::handle(g_error), py::handle(PyExc_ValueError));
  g_input_error = new_error(m, "InputError", input_bases.ptr(), "A value PairLab refuses.");

  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const StudyError& e) {
      PyErr_SetString(g_study_error, e.what());
    } catch (const trainer::ModelFileError& e) {
      PyErr_SetString(g_model_file_error, e.what());
    } catch (const py::builtin_exception&) {
      throw;  // this module's own ValueError and friends: pybind11 raises them as they are
    } catch (const std::exception& e) {
      // The rest by the library's kind (dataset/errors.h), as the CLI gives exit codes.
      switch (kind_of(e)) {
        case ErrorKind::RefusedInput:
        case ErrorKind::Usage:  // a call Python made wrongly: a value refused, to Python
          PyErr_SetString(g_input_error, e.what());
          return;
        case ErrorKind::Disk:
        case ErrorKind::Server:
        case ErrorKind::Device:
          PyErr_SetString(g_error, e.what());
          return;
        case ErrorKind::Internal:
          throw;  // a bug, not a refusal: pybind11's RuntimeError (MemoryError, ...) with its words
      }
    }
  });
}

}  // namespace pairlab::python
