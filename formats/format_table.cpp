// The registry of formats (format_table.h): one line per format, in menu order.
#include "formats/format_table.h"

namespace pairlab::formats {

#define PAIRLAB_FORMATS(X) \
  X(csv)                   \
  X(ntu)                   \
  X(bvh)                   \
  X(c3d)                   \
  X(hdf5)                  \
  X(eaf)                   \
  X(trc)

#define PAIRLAB_DECLARE_FORMAT(name) Format name##_format();
PAIRLAB_FORMATS(PAIRLAB_DECLARE_FORMAT)
#undef PAIRLAB_DECLARE_FORMAT

const std::vector<Format>& format_table() {
#define PAIRLAB_LIST_FORMAT(name) name##_format(),
  static const std::vector<Format> table{PAIRLAB_FORMATS(PAIRLAB_LIST_FORMAT)};
#undef PAIRLAB_LIST_FORMAT
  return table;
}

const Format* find_format(const std::string& name) {
  for (const Format& format : format_table()) {
    if (format.name == name) return &format;
  }
  return nullptr;
}

std::string format_names(bool importable) {
  std::string names;
  for (const Format& format : format_table()) {
    if (importable ? !format.import : !format.exporter) continue;
    names += (names.empty() ? "" : ", ") + format.name;
  }
  return names;
}

}  // namespace pairlab::formats
