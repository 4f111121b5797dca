// ELAN import (eaf.h): every document read and checked inside one transaction.
#include <tinyxml2.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <map>

#include "annotate/records.h"
#include "dataset/input_file.h"
#include "dataset/number_text.h"
#include "dataset/plausibility.h"
#include "formats/eaf.h"
#include "formats/eaf_tiers.h"
#include "formats/export_takes.h"
#include "formats/format_error.h"

namespace pairlab::formats {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

struct Document {
  std::string name;  // for messages
  const XMLElement* root = nullptr;

  [[noreturn]] void fail(const XMLElement* at, const std::string& message) const {
    throw FormatError(name, at ? at->GetLineNum() : 0, message);
  }
  std::string attribute(const XMLElement* e, const char* key) const {
    const char* v = e->Attribute(key);
    return v ? v : "";
  }
};

Take match_take(const Study& study, const Document& doc) {
  const XMLElement* header = doc.root->FirstChildElement("HEADER");
  if (!header) doc.fail(doc.root, "no HEADER element");
  for (const XMLElement* p = header->FirstChildElement("PROPERTY"); p;
       p = p->NextSiblingElement("PROPERTY")) {
    if (doc.attribute(p, "NAME") != kEafTakeProperty) continue;
    const std::string key = p->GetText() ? p->GetText() : "";
    if (auto take = study.find_take(key)) return *take;
    doc.fail(p, "no take '" + key + "' in the study");
  }
  const XMLElement* media = header->FirstChildElement("MEDIA_DESCRIPTOR");
  if (!media) doc.fail(header, "neither a pairlab:take property nor a linked media names the take");
  std::string url = doc.attribute(media, "RELATIVE_MEDIA_URL");
  if (url.empty()) url = doc.attribute(media, "MEDIA_URL");
  const std::string stem = fs::path(url).stem().string();
  if (auto take = study.find_take(stem)) return *take;
  for (const Take& t : study.takes()) {
    if (file_stem(t) == stem) return t;
  }
  doc.fail(media, "no take in the study matches the linked media '" + url + "'");
}

bool notes_were_left_out(const Document& doc) {
  const XMLElement* header = doc.root->FirstChildElement("HEADER");
  for (const XMLElement* p = header ? header->FirstChildElement("PROPERTY") : nullptr; p;
       p = p->NextSiblingElement("PROPERTY")) {
    if (doc.attribute(p, "NAME") == kEafNotesProperty && p->GetText() &&
        std::string(p->GetText()) == kEafNotesLeftOut) {
      return true;
    }
  }
  return false;
}

struct Pending {
  Annotation annotation;
  const XMLElement* tier = nullptr;  // the first tier of this annotator, for messages
  bool any = false;
};

void read_value(const Document& doc, const XMLElement* at, const std::string& kind,
                const std::string& value, long long begin, long long end, const FrameTimes& times,
                Annotation& a) {
  if (kind == "contact") {
    if (a.contact_frame) doc.fail(at, "a second contact in one tier");
    a.contact_frame = times.frame_at(begin);
  } else if (kind == "hands") {
    if (value.size() != 2) doc.fail(at, "hands '" + value + "': A's then B's hand, e.g. RL or B-");
    for (int p = 0; p < 2; ++p) {
      const char c = value[static_cast<std::size_t>(p)];
      if (c == '-') continue;
      if (c != 'L' && c != 'R' && c != 'B')
        doc.fail(at, "hands '" + value + "': '" + c + "' is not L, R, B or -");
      (p == 0 ? a.hand_a : a.hand_b) = hand_from_code(c);
    }
  } else if (kind == "flags") {
    try {
      a.flags |= annotate::parse_flags(value);
    } catch (const annotate::AnnotationError& e) {
      doc.fail(at, e.what());
    }
  } else if (kind == "trim") {
    if (value != "kept" && value != "kept from" && value != "kept until") {
      doc.fail(at, "trim '" + value + "': use kept, kept from or kept until");
    }
    if (value != "kept until") a.trim_start = times.frame_at(begin);
    if (value != "kept from") a.trim_end = times.last_frame_before(end);
  } else if (kind == "review") {
    std::string decision = value;
    const std::string mark = " adjudicated";
    if (decision.size() > mark.size() &&
        decision.compare(decision.size() - mark.size(), mark.size(), mark) == 0) {
      a.adjudicated = true;
      decision.resize(decision.size() - mark.size());
    }
    if (decision == "accepted") {
      a.accepted = true;
    } else if (decision == "rejected") {
      a.accepted = false;
    } else if (decision != "undecided") {
      doc.fail(at, "review '" + value + "': use accepted, rejected or undecided [adjudicated]");
    }
  } else if (kind == "note") {
    a.note = a.note.empty() ? value : a.note + "\n" + value;
  }
}

void import_document(Study& study, const fs::path& path, EafImportReport& report) {
  tinyxml2::XMLDocument xml;
  Document doc{path.filename().string(), nullptr};
  InputFile file(path);
  if (!file.is_open()) throw FormatError(doc.name, 0, file.problem());
  std::string text;
  try {
    text = file.read_all();
  } catch (const std::runtime_error& e) {
    throw FormatError(doc.name, 0, e.what());
  }
  if (xml.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw FormatError(doc.name, xml.ErrorLineNum(), std::string("not XML: ") + xml.ErrorStr());
  }
  doc.root = xml.FirstChildElement("ANNOTATION_DOCUMENT");
  if (!doc.root) doc.fail(xml.RootElement(), "not an ELAN document (no ANNOTATION_DOCUMENT)");
  const Take take = match_take(study, doc);
  const FrameTimes times(study.frames(take.id), take.fps);
  if (times.start_ms.empty()) doc.fail(doc.root, "take '" + take.key + "' has no frames");

  std::map<std::string, long long> slots;
  if (const XMLElement* order = doc.root->FirstChildElement("TIME_ORDER")) {
    for (const XMLElement* s = order->FirstChildElement("TIME_SLOT"); s;
         s = s->NextSiblingElement("TIME_SLOT")) {
      // A slot without a time is ELAN's unaligned one; a time is read by PairLab's number rule
      // (tinyxml2 would take 0x708 as hex) and must lie within the take.
      const char* value = s->Attribute("TIME_VALUE");
      if (value == nullptr) continue;
      std::string problem;
      const auto ms = read_whole_number(value, &problem);
      if (!ms) doc.fail(s, "TIME_VALUE " + shown_number_text(value) + " " + problem);
      if (std::string why = annotation_time_problem(*ms, times.end_ms); !why.empty()) {
        doc.fail(s, "TIME_VALUE: " + why + " (take '" + take.key + "')");
      }
      slots[doc.attribute(s, "TIME_SLOT_ID")] = *ms;
    }
  }
  const std::string author = doc.attribute(doc.root, "AUTHOR");
  std::map<std::string, Pending> by_annotator;
  std::vector<std::string> order;  // annotators in file order
  for (const XMLElement* tier = doc.root->FirstChildElement("TIER"); tier;
       tier = tier->NextSiblingElement("TIER")) {
    const std::string id = doc.attribute(tier, "TIER_ID");
    const auto at_sign = id.find('@');
    const std::string kind = id.substr(0, at_sign);
    if (std::find(std::begin(kEafTiers), std::end(kEafTiers), kind) == std::end(kEafTiers)) {
      ++report.tiers_ignored;
      continue;
    }
    std::string annotator = doc.attribute(tier, "ANNOTATOR");
    if (annotator.empty() && at_sign != std::string::npos) annotator = id.substr(at_sign + 1);
    if (annotator.empty()) annotator = author;
    for (const XMLElement* wrap = tier->FirstChildElement("ANNOTATION"); wrap;
         wrap = wrap->NextSiblingElement("ANNOTATION")) {
      const XMLElement* aligned = wrap->FirstChildElement("ALIGNABLE_ANNOTATION");
      if (!aligned) doc.fail(wrap, "tier " + id + ": only time-aligned annotations can be read");
      if (annotator.empty()) {
        doc.fail(tier,
                 "tier " + id + " names no annotator (set the tier's annotator or the author)");
      }
      const auto begin = slots.find(doc.attribute(aligned, "TIME_SLOT_REF1"));
      const auto end = slots.find(doc.attribute(aligned, "TIME_SLOT_REF2"));
      if (begin == slots.end() || end == slots.end()) {
        doc.fail(aligned, "tier " + id + ": the annotation's time slots have no time");
      }
      const XMLElement* value = aligned->FirstChildElement("ANNOTATION_VALUE");
      const std::string text = value && value->GetText() ? value->GetText() : "";
      auto [entry, fresh] = by_annotator.try_emplace(annotator);
      if (fresh) {
        order.push_back(annotator);
        entry->second.tier = tier;
        entry->second.annotation.take_id = take.id;
        entry->second.annotation.annotator = annotator;
      }
      entry->second.any = true;
      read_value(doc, aligned, kind, text, begin->second, end->second, times,
                 entry->second.annotation);
    }
  }
  const bool notes_left_out = notes_were_left_out(doc);
  for (const auto& who : order) {
    Pending& p = by_annotator[who];
    if (notes_left_out && p.annotation.note.empty()) {
      if (const auto current = study.current_annotation(take.id, who)) {
        p.annotation.note = current->note;
      }
    }
    if (who == kSimulatorAnnotator) {
      ++report.ground_truth_left_out;
      continue;
    }
    try {
      annotate::validate_annotation(take, p.annotation);
      report.annotation_ids.push_back(study.add_annotation(p.annotation));
    } catch (const std::exception& e) {
      doc.fail(p.tier, e.what());
    }
    ++report.annotations;
  }
  ++report.files;
}

}  // namespace

EafImportReport import_eaf(Study& study, const fs::path& path, const Progress& progress) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    // Every .eaf entry but folders: one that is not a regular file is refused by name below.
    for (const auto& entry : fs::directory_iterator(path)) {
      if (!entry.is_directory() && entry.path().extension() == ".eaf")
        files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw StudyError("no .eaf files in " + path.string());
  } else if (fs::exists(fs::symlink_status(path, ec))) {
    files.push_back(path);
  } else {
    throw StudyError("no file or folder " + path.string());
  }
  EafImportReport report;
  study.transaction([&] {
    int done = 0;
    for (const fs::path& file : files) {
      import_document(study, file, report);
      report_progress(progress, ++done, static_cast<int>(files.size()));
    }
  });
  return report;
}

}  // namespace pairlab::formats
