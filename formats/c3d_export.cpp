// C3D export (c3d.h). C3D is little-endian here (processor type 84, Intel), as PairLab only
// runs on little-endian machines; the header and parameter layout follow the C3D User Guide.
#include <cstdint>
#include <cstring>
#include <set>

#include "dataset/export_folder.h"
#include "dataset/output_file.h"
#include "formats/c3d.h"
#include "formats/export_takes.h"

namespace pairlab::formats {
namespace {

constexpr std::size_t kBlock = 512;
constexpr int kLabelLength = 32;

class Bytes {
 public:
  template <typename T>
  void put(T value) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, &value, sizeof(T));
    data.insert(data.end(), raw, raw + sizeof(T));
  }
  void text(const std::string& s) { data.insert(data.end(), s.begin(), s.end()); }
  void pad_to_block() { data.resize((data.size() + kBlock - 1) / kBlock * kBlock, 0); }
  std::vector<unsigned char> data;
};

// The parameter section's records: groups and parameters, each pointing to the next.
class Parameters {
 public:
  void group(std::int8_t id, const std::string& name) {
    begin(name, static_cast<std::int8_t>(-id));
    end_record();
  }
  void int16(std::int8_t group, const std::string& name, std::int16_t value) {
    begin(name, group);
    header(2, {});
    out_.put(value);
    end_record();
  }
  void real(std::int8_t group, const std::string& name, float value) {
    begin(name, group);
    header(4, {});
    out_.put(value);
    end_record();
  }
  void strings(std::int8_t group, const std::string& name, const std::vector<std::string>& items,
               int length) {
    begin(name, group);
    header(-1, {static_cast<std::uint8_t>(length), static_cast<std::uint8_t>(items.size())});
    for (const auto& item : items) {
      std::string padded = item.substr(0, static_cast<std::size_t>(length));
      padded.resize(static_cast<std::size_t>(length), ' ');
      out_.text(padded);
    }
    end_record();
  }
  // The bytes of the section, the last record pointing nowhere, padded to whole blocks.
  std::vector<unsigned char> finish(int& blocks) {
    if (last_offset_ != std::string::npos) {
      out_.data[last_offset_] = 0;
      out_.data[last_offset_ + 1] = 0;
    }
    Bytes section;
    section.put<std::uint8_t>(0x01);
    section.put<std::uint8_t>(0x50);
    const std::size_t total = 4 + out_.data.size() + 2;  // and a zero-length name at the end
    blocks = static_cast<int>((total + kBlock - 1) / kBlock);
    section.put<std::uint8_t>(static_cast<std::uint8_t>(blocks));
    section.put<std::uint8_t>(84);
    section.data.insert(section.data.end(), out_.data.begin(), out_.data.end());
    section.pad_to_block();
    return section.data;
  }

 private:
  void begin(const std::string& name, std::int8_t group) {
    out_.put(static_cast<std::int8_t>(name.size()));
    out_.put(group);
    out_.text(name);
    offset_at_ = out_.data.size();
    out_.put<std::int16_t>(0);  // filled by end_record
  }
  void header(std::int8_t type, const std::vector<std::uint8_t>& dims) {
    out_.put(type);
    out_.put(static_cast<std::uint8_t>(dims.size()));
    for (auto d : dims) out_.put(d);
  }
  void end_record() {
    out_.put<std::uint8_t>(0);  // no description
    const auto next = static_cast<std::int16_t>(out_.data.size() - offset_at_);
    std::memcpy(&out_.data[offset_at_], &next, 2);
    last_offset_ = offset_at_;
  }

  Bytes out_;
  std::size_t offset_at_ = 0;
  std::size_t last_offset_ = std::string::npos;
};

void write_take(const std::filesystem::path& path, const Take& take,
                const std::vector<Frame>& frames) {
  const Layout& layout = layout_by_name(take.layout);
  std::vector<std::string> labels;
  for (const char* person : {"A_", "B_"}) {
    for (const auto& joint : layout.joints) labels.push_back(person + joint);
  }
  const auto points = static_cast<std::int16_t>(labels.size());
  const auto rate = static_cast<float>(take.fps);

  // DATA_START depends on the section's size, which does not depend on DATA_START's value:
  // built once to measure, once to keep.
  const auto section_for = [&](std::int16_t data_start, int& blocks) {
    Parameters params;
    params.group(1, "POINT");
    params.int16(1, "USED", points);
    params.int16(1, "FRAMES", static_cast<std::int16_t>(static_cast<std::uint16_t>(frames.size())));
    params.real(1, "SCALE", -1.0f);
    params.real(1, "RATE", rate);
    params.int16(1, "DATA_START", data_start);
    params.strings(1, "UNITS", {"mm"}, 2);
    params.strings(1, "LABELS", labels, kLabelLength);
    params.strings(1, "X_SCREEN", {"+X"}, 2);
    params.strings(1, "Y_SCREEN", {"+Y"}, 2);
    params.group(2, "ANALOG");
    params.int16(2, "USED", 0);
    params.real(2, "RATE", rate);
    return params.finish(blocks);
  };
  int blocks = 0;
  section_for(0, blocks);
  const auto data_start = static_cast<std::int16_t>(2 + blocks);
  const std::vector<unsigned char> section = section_for(data_start, blocks);

  Bytes header;
  header.put<std::uint8_t>(2);  // the parameter section's first block
  header.put<std::uint8_t>(0x50);
  header.put<std::int16_t>(points);
  header.put<std::int16_t>(0);  // analog measurements per frame
  header.put<std::uint16_t>(1);
  header.put<std::uint16_t>(static_cast<std::uint16_t>(frames.size()));
  header.put<std::int16_t>(0);  // maximum interpolation gap
  header.put<float>(-1.0f);     // negative scale: float data, in POINT:UNITS
  header.put<std::int16_t>(data_start);
  header.put<std::int16_t>(0);  // analog samples per frame
  header.put<float>(rate);
  header.pad_to_block();

  Bytes data;
  for (const Frame& f : frames) {
    for (const Pose* pose : {&f.a, &f.b}) {
      for (int j = 0; j < layout.joint_count(); ++j) {
        const bool known = j < pose->joint_count() && pose->known(j);
        for (int c = 0; c < 3; ++c) data.put<float>(known ? pose->position(c, j) * 1000.0f : 0.0f);
        // Residual: -1 invalid (not tracked), 0 tracked, 1 inferred.
        data.put<float>(!known ? -1.0f : pose->state[j] == JointState::Inferred ? 1.0f : 0.0f);
      }
    }
  }
  data.pad_to_block();

  OutputFile out(path);
  for (const std::vector<unsigned char>* part :
       std::initializer_list<const std::vector<unsigned char>*>{&header.data, &section,
                                                                &data.data}) {
    out.write(part->data(), part->size());
  }
  out.close();
}

}  // namespace

C3dExportReport export_c3d(const Study& study, const std::filesystem::path& folder,
                           const std::optional<std::vector<Id>>& ids, const Progress& progress) {
  const std::vector<Take> takes = takes_to_export(study, ids);
  for (const Take& t : takes) {
    if (t.frame_count > 65535) {
      throw StudyError("take '" + t.key + "' has " + std::to_string(t.frame_count) +
                       " frames; a C3D file holds at most 65535");
    }
  }
  C3dExportReport report;
  write_export_folder(folder, {}, [&](const std::filesystem::path& out) {
    std::set<std::string> names;
    for (const Take& t : takes) {
      std::string stem = file_stem(t);
      if (!names.insert(stem).second) stem += "-" + std::to_string(t.id);
      const auto frames = study.frames(t.id);
      write_take(out / (stem + ".c3d"), t, frames);
      ++report.takes;
      report.frames += static_cast<int>(frames.size());
      report_progress(progress, report.takes, static_cast<int>(takes.size()));
    }
  });
  return report;
}

}  // namespace pairlab::formats
