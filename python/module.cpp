// import pairlab: a study read from Python through the same libraries as the `pairlab` command
// (docs/python.md). Read-only: nothing here writes to a study.
#include "python/bindings.h"
#include "schema/version.h"

PYBIND11_MODULE(pairlab, m) {
  using namespace pairlab::python;
  m.doc() =
      "PairLab studies from Python: participants, takes, splits, runs and annotations, a take's "
      "frames as NumPy arrays, the training set of a split, a stored model's generator.";
  m.attr("__version__") = pairlab::code_version();
  bind_errors(m);
  bind_records(m);
  bind_frames(m);
  bind_generator(m);
  bind_study(m);
}
