// PairLab CSV v1 export (csv.h), written into a fresh folder beside the destination and
// renamed into place when complete (docs/decisions/2026-12-16-export-replace.md).
#include <algorithm>
#include <iterator>
#include <map>
#include <set>

#include "dataset/csv.h"
#include "dataset/export_folder.h"

namespace pairlab {
namespace fs = std::filesystem;
namespace {

constexpr const char* kFormatFiles[] = {"takes.csv", "frames.csv", "annotations.csv",
                                        "participants.csv"};

// The joint columns: the joints of every layout used, first layout first, shared names once.
std::vector<std::string> joint_columns(const std::vector<Take>& takes) {
  std::vector<std::string> layouts;
  for (const Take& t : takes) {
    if (std::find(layouts.begin(), layouts.end(), t.layout) == layouts.end()) {
      layouts.push_back(t.layout);
    }
  }
  if (layouts.empty()) layouts.push_back("kinect_v2");
  std::vector<std::string> joints;
  std::set<std::string> seen;
  for (const auto& name : layouts) {
    for (const auto& joint : layout_by_name(name).joints) {
      if (seen.insert(joint).second) joints.push_back(joint);
    }
  }
  return joints;
}

void write_person(CsvWriter& out, const Take& take, const Frame& frame, char person,
                  const std::vector<int>& joint_of_column) {
  out.field(std::string_view(take.key));
  out.field(static_cast<long long>(frame.index));
  out.field(frame.time_s);
  out.field(std::string_view(person == 'A' ? "A" : "B"));
  const Pose& pose = person == 'A' ? frame.a : frame.b;
  for (int joint : joint_of_column) {
    if (joint < 0) {  // not a joint of this take's layout
      for (int i = 0; i < 4; ++i) out.empty();
      continue;
    }
    const bool known = joint < pose.joint_count() && pose.known(joint);
    if (known) {
      for (int c = 0; c < 3; ++c) out.field(pose.position(c, joint));
      out.field(static_cast<long long>(pose.state[joint]));
    } else {
      for (int i = 0; i < 3; ++i) out.empty();
      out.field(0LL);
    }
  }
  out.field(frame.host_time_us);
  out.end_row();
}

}  // namespace

std::string csv_source_text(const Take& take) {
  const std::string code = take_source_code(take.source);
  return take.source_detail.empty() ? code : code + ": " + take.source_detail;
}

namespace {

// The folder's files, takes.csv last: a folder cut short anywhere cannot be imported.
CsvExportReport write_files(const Study& study, const fs::path& folder,
                            const std::vector<Take>& takes, const CsvExportOptions& options) {
  std::set<Id> people;
  for (const Take& t : takes) people.insert({t.participant_a, t.participant_b});
  std::vector<Participant> participants;
  std::map<Id, std::string> codes;
  for (const auto& p : study.participants()) {
    if (!people.count(p.id)) continue;
    codes[p.id] = p.code;
    participants.push_back(p);
  }

  CsvExportReport report;
  {
    const auto joints = joint_columns(takes);
    CsvWriter out(folder / "frames.csv");
    for (const char* column : {"take", "frame", "time_s", "person"}) {
      out.field(std::string_view(column));
    }
    for (const auto& joint : joints) {
      for (const char* suffix : {"_x", "_y", "_z", "_state"}) out.field(joint + suffix);
    }
    // A PairLab extension after the format's columns: v1 readers ignore it.
    out.field(std::string_view("host_time_us"));
    out.end_row();
    int done = 0;
    for (const Take& t : takes) {
      const Layout& layout = layout_by_name(t.layout);
      std::vector<int> joint_of_column;
      for (const auto& joint : joints) joint_of_column.push_back(layout.index_of(joint));
      for (const Frame& frame : study.frames(t.id)) {
        write_person(out, t, frame, 'A', joint_of_column);
        write_person(out, t, frame, 'B', joint_of_column);
        ++report.frames;
      }
      report_progress(options.progress, ++done, static_cast<int>(takes.size()));
    }
    out.close();
  }
  if (options.annotations) {
    CsvWriter out(folder / "annotations.csv");
    for (const char* column : {"take", "annotator", "contact_frame", "hand_a", "hand_b",
                               "trim_start", "trim_end", "accepted"}) {
      out.field(std::string_view(column));
    }
    if (options.notes) out.field(std::string_view("note"));
    out.end_row();
    const auto optional_int = [&](const std::optional<int>& v) {
      v ? out.field(static_cast<long long>(*v)) : out.empty();
    };
    const auto optional_hand = [&](const std::optional<Hand>& h) {
      h ? out.field(std::string_view(std::string(1, hand_code(*h)))) : out.empty();
    };
    for (const Take& t : takes) {
      std::set<std::string> annotators;
      for (const auto& a : study.annotation_history(t.id)) annotators.insert(a.annotator);
      for (const auto& who : annotators) {
        const Annotation a = *study.current_annotation(t.id, who);
        out.field(std::string_view(t.key));
        out.field(std::string_view(a.annotator));
        optional_int(a.contact_frame);
        optional_hand(a.hand_a);
        optional_hand(a.hand_b);
        optional_int(a.trim_start);
        optional_int(a.trim_end);
        a.accepted ? out.field(static_cast<long long>(*a.accepted ? 1 : 0)) : out.empty();
        if (options.notes) out.field(std::string_view(a.note));
        out.end_row();
        ++report.annotations;
      }
    }
    out.close();
  }
  if (options.participants) {
    CsvWriter out(folder / "participants.csv");
    for (const char* column : {"code", "height_m", "handedness", "consent_date"}) {
      out.field(std::string_view(column));
    }
    if (options.notes) out.field(std::string_view("note"));
    out.end_row();
    for (const auto& p : participants) {
      out.field(std::string_view(p.code));
      out.field(p.height_m);
      out.field(std::string_view(std::string(1, handedness_code(p.handedness))));
      out.field(std::string_view(p.consent_date));
      if (options.notes) out.field(std::string_view(p.note));
      out.end_row();
      ++report.participants;
    }
    out.close();
  }
  {
    CsvWriter out(folder / "takes.csv");
    for (const char* column :
         {"take", "participant_a", "participant_b", "hands", "height", "fps", "layout", "source"}) {
      out.field(std::string_view(column));
    }
    out.end_row();
    for (const Take& t : takes) {
      out.field(std::string_view(t.key));
      out.field(std::string_view(codes.at(t.participant_a)));
      out.field(std::string_view(codes.at(t.participant_b)));
      t.hands ? out.field(std::string_view(t.hands->code())) : out.empty();
      t.height ? out.field(std::string_view(height_code(*t.height))) : out.empty();
      out.field(t.fps);
      out.field(std::string_view(t.layout));
      out.field(std::string_view(csv_source_text(t)));
      out.end_row();
      ++report.takes;
    }
    out.close();
  }
  return report;
}

}  // namespace

CsvExportReport export_csv(const Study& study, const std::filesystem::path& folder,
                           const CsvExportOptions& options) {
  ExportFolderRules rules;
  rules.earlier_export_file = [](const std::string& name) {
    return std::find_if(std::begin(kFormatFiles), std::end(kFormatFiles),
                        [&](const char* f) { return name == f; }) != std::end(kFormatFiles);
  };
  CsvExportReport report;
  write_export_folder(folder, rules, [&](const fs::path& work) {
    std::vector<Take> takes;
    if (options.takes) {
      for (Id id : *options.takes) takes.push_back(study.take(id));
    } else {
      TakeFilter filter;
      filter.status = TakeStatus::Complete;
      takes = study.takes(filter);
    }
    report = write_files(study, work, takes, options);
  });
  return report;
}

}  // namespace pairlab
