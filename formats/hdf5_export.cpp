// HDF5 export (hdf5.h), through the HDF5 C API (Debian's libhdf5, built thread-safe).
#include <hdf5.h>

#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "annotate/records.h"
#include "dataset/csv.h"
#include "dataset/export_folder.h"
#include "dataset/output_file.h"
#include "formats/export_takes.h"
#include "formats/hdf5.h"

namespace pairlab::formats {
namespace {

// Owns one HDF5 identifier; a negative id is HDF5's failure, turned into a StudyError naming
// what was being written, so no call's failure goes unnoticed.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id_ < 0) throw StudyError("HDF5 could not " + what);
  }
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  // Closes now, so a failure to flush is reported rather than lost in a destructor.
  void close(const std::string& what) {
    const herr_t status = close_(id_);
    id_ = -1;
    if (status < 0) throw StudyError("HDF5 could not " + what);
  }
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// How much the in-memory file grows at a time.
constexpr std::size_t kCoreIncrement = 16 << 20;

void check(herr_t status, const std::string& what) {
  if (status < 0) throw StudyError("HDF5 could not " + what);
}

Handle utf8_string_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "make a string type");
  check(H5Tset_size(type, H5T_VARIABLE), "make a string type");
  check(H5Tset_cset(type, H5T_CSET_UTF8), "make a string type");
  return type;
}

// Scalar attributes; h5py reads them as str, int and float.
void attribute(hid_t object, const char* name, const std::string& value) {
  Handle type = utf8_string_type();
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a scalar");
  Handle attr(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("create attribute ") + name);
  const char* text = value.c_str();
  check(H5Awrite(attr, type, &text), std::string("write attribute ") + name);
}

template <typename T>
void attribute(hid_t object, const char* name, T value, hid_t file_type, hid_t memory_type) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a scalar");
  Handle attr(H5Acreate2(object, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("create attribute ") + name);
  check(H5Awrite(attr, memory_type, &value), std::string("write attribute ") + name);
}

void int_attribute(hid_t object, const char* name, long long value) {
  attribute(object, name, static_cast<std::int64_t>(value), H5T_STD_I64LE, H5T_NATIVE_INT64);
}

void double_attribute(hid_t object, const char* name, double value) {
  attribute(object, name, value, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

void strings_attribute(hid_t object, const char* name, const std::vector<std::string>& values) {
  Handle type = utf8_string_type();
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "make a list");
  Handle attr(H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("create attribute ") + name);
  std::vector<const char*> texts;
  for (const auto& v : values) texts.push_back(v.c_str());
  check(H5Awrite(attr, type, texts.data()), std::string("write attribute ") + name);
}

void ints_attribute(hid_t object, const char* name, const std::vector<int>& values) {
  const hsize_t n = values.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "make a list");
  Handle attr(H5Acreate2(object, name, H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              std::string("create attribute ") + name);
  check(H5Awrite(attr, H5T_NATIVE_INT, values.data()), std::string("write attribute ") + name);
}

void dataset(hid_t group, const char* name, hid_t file_type, hid_t memory_type,
             const std::vector<hsize_t>& dims, const void* data) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
               std::string("make the shape of ") + name);
  Handle set(H5Dcreate2(group, name, file_type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose, std::string("create dataset ") + name);
  check(H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
        std::string("write dataset ") + name);
}

void strings_dataset(hid_t group, const char* name, const std::vector<std::string>& values) {
  Handle type = utf8_string_type();
  std::vector<const char*> texts;
  for (const auto& v : values) texts.push_back(v.c_str());
  dataset(group, name, type, type, {values.size()}, texts.data());
}

Handle group(hid_t parent, const std::string& name) {
  return Handle(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                "create group " + name);
}

void write_person(hid_t take_group, const char* name, const std::string& state_name,
                  const std::vector<Frame>& frames, int joints, bool person_a) {
  const std::size_t n = frames.size();
  std::vector<float> xyz(n * static_cast<std::size_t>(joints) * 3,
                         std::numeric_limits<float>::quiet_NaN());
  std::vector<std::uint8_t> states(n * static_cast<std::size_t>(joints), 0);
  for (std::size_t f = 0; f < n; ++f) {
    const Pose& pose = person_a ? frames[f].a : frames[f].b;
    for (int j = 0; j < joints && j < pose.joint_count(); ++j) {
      const std::size_t at = f * static_cast<std::size_t>(joints) + static_cast<std::size_t>(j);
      states[at] = static_cast<std::uint8_t>(pose.state[j]);
      if (!pose.known(j)) continue;
      for (int c = 0; c < 3; ++c) xyz[at * 3 + static_cast<std::size_t>(c)] = pose.position(c, j);
    }
  }
  const auto jn = static_cast<hsize_t>(joints);
  dataset(take_group, name, H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, {n, jn, 3}, xyz.data());
  dataset(take_group, state_name.c_str(), H5T_STD_U8LE, H5T_NATIVE_UINT8, {n, jn}, states.data());
}

void write_annotation(hid_t take_group, const Annotation& a) {
  Handle g = group(take_group, "annotation");
  attribute(g, "annotator", a.annotator);
  int_attribute(g, "version", a.version);
  if (a.contact_frame) int_attribute(g, "contact_frame", *a.contact_frame);
  if (a.hand_a) attribute(g, "hand_a", std::string(1, hand_code(*a.hand_a)));
  if (a.hand_b) attribute(g, "hand_b", std::string(1, hand_code(*a.hand_b)));
  if (a.trim_start) int_attribute(g, "trim_start", *a.trim_start);
  if (a.trim_end) int_attribute(g, "trim_end", *a.trim_end);
  if (a.accepted) int_attribute(g, "accepted", *a.accepted ? 1 : 0);
  attribute(g, "flags", annotate::flags_text(a.flags));
}

void write_take(hid_t takes_group, const std::string& name, const Study& study, const Take& t,
                const std::vector<Frame>& frames, const std::map<Id, std::string>& codes,
                Hdf5ExportReport& report) {
  const Layout& layout = layout_by_name(t.layout);
  Handle g = group(takes_group, name);
  attribute(g, "key", t.key);
  attribute(g, "participant_a", codes.at(t.participant_a));
  attribute(g, "participant_b", codes.at(t.participant_b));
  double_attribute(g, "fps", t.fps);
  attribute(g, "layout", t.layout);
  strings_attribute(g, "joints", layout.joints);
  ints_attribute(g, "parents", layout.parent);
  if (t.hands) attribute(g, "hands", t.hands->code());
  if (t.height) attribute(g, "height", height_code(*t.height));
  attribute(g, "source", csv_source_text(t));

  write_person(g, "a", "a_state", frames, layout.joint_count(), true);
  write_person(g, "b", "b_state", frames, layout.joint_count(), false);
  std::vector<double> times;
  for (const Frame& f : frames) times.push_back(f.time_s);
  dataset(g, "time_s", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {times.size()}, times.data());

  if (const auto a = study.adjudicated_annotation(t.id)) {
    write_annotation(g, *a);
    ++report.annotated;
  }
}

// Membership of the exported takes only: a split's other takes are not in the file.
void write_splits(hid_t file, const Study& study, const std::map<Id, std::string>& group_of,
                  Hdf5ExportReport& report) {
  Handle splits = group(file, "splits");
  std::set<std::string> names;
  for (const Split& s : study.splits()) {
    std::string name = safe_name(s.name);
    if (!names.insert(name).second) {
      name += "-" + std::to_string(s.id);
      names.insert(name);
    }
    Handle g = group(splits, name);
    attribute(g, "name", s.name);
    attribute(g, "kind", split_kind_code(s.kind));
    int_attribute(g, "seed", s.seed);
    double_attribute(g, "test_fraction", s.test_fraction);
    for (const auto& [part, ids] : {std::pair{"train", &s.train}, std::pair{"test", &s.test}}) {
      std::vector<std::string> names;
      for (Id id : *ids) {
        if (const auto it = group_of.find(id); it != group_of.end()) names.push_back(it->second);
      }
      strings_dataset(g, part, names);
    }
    ++report.splits;
  }
}

}  // namespace

Hdf5ExportReport export_hdf5(const Study& study, const std::filesystem::path& folder,
                             const std::optional<std::vector<Id>>& ids, const Progress& progress) {
  const std::vector<Take> takes = takes_to_export(study, ids);
  const auto codes = participant_codes(study);
  Hdf5ExportReport report;
  write_export_folder(folder, {}, [&](const std::filesystem::path& out) {
    // HDF5 prints its error stack to stderr by default; failures are reported as StudyError.
    H5E_auto2_t old_handler = nullptr;
    void* old_data = nullptr;
    H5Eget_auto2(H5E_DEFAULT, &old_handler, &old_data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    struct Restore {
      H5E_auto2_t handler;
      void* data;
      ~Restore() { H5Eset_auto2(H5E_DEFAULT, handler, data); }
    } restore{old_handler, old_data};

    const std::string path = (out / kHdf5File).string();
    // Built in memory (HDF5's core driver, no file behind it) and written by us: HDF5's own
    // writes cannot be trusted with a full disk. A failed close there leaves the file open
    // inside the library, which then crashed the program at exit (H5F__close_cb). In memory
    // nothing HDF5 does can meet the disk; our writes are checked (dataset/output_file.h).
    Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "make file access properties");
    check(H5Pset_fapl_core(access, kCoreIncrement, false), "build the file in memory");
    std::vector<unsigned char> image;
    {
      Handle file(H5Fcreate(path.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, access), H5Fclose,
                  "create " + path);
      attribute(file, "format", "pairlab-hdf5");
      int_attribute(file, "format_version", kHdf5LayoutVersion);
      std::map<Id, std::string> group_of;
      {
        Handle takes_group = group(file, "takes");
        std::set<std::string> names;
        int done = 0;
        for (const Take& t : takes) {
          std::string name = file_stem(t);
          if (!names.insert(name).second) {
            name += "-" + std::to_string(t.id);
            names.insert(name);
          }
          const auto frames = study.frames(t.id);
          write_take(takes_group, name, study, t, frames, codes, report);
          group_of[t.id] = name;
          ++report.takes;
          report.frames += static_cast<int>(frames.size());
          report_progress(progress, ++done, static_cast<int>(takes.size()));
        }
      }
      write_splits(file, study, group_of, report);
      check(H5Fflush(file, H5F_SCOPE_GLOBAL), "finish " + path);
      const ssize_t size = H5Fget_file_image(file, nullptr, 0);
      if (size < 0) throw StudyError("HDF5 could not finish " + path);
      image.resize(static_cast<std::size_t>(size));
      if (H5Fget_file_image(file, image.data(), image.size()) != size) {
        throw StudyError("HDF5 could not finish " + path);
      }
      file.close("finish " + path);
    }
    OutputFile file(out / kHdf5File);
    file.write(image.data(), image.size());
    file.close();
  });
  return report;
}

}  // namespace pairlab::formats
