// ELAN export (eaf.h).
#include <tinyxml2.h>

#include <algorithm>
#include <set>

#include "annotate/records.h"
#include "dataset/export_folder.h"
#include "dataset/output_file.h"
#include "formats/eaf.h"
#include "formats/eaf_tiers.h"
#include "formats/export_takes.h"

namespace pairlab::formats {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

struct Span {
  std::string tier;
  long long begin_ms = 0;
  long long end_ms = 0;
  std::string value;
};

std::string hand_letter(const std::optional<Hand>& hand) {
  return hand ? std::string(1, hand_code(*hand)) : std::string("-");
}

void add_spans(const Annotation& a, const FrameTimes& times, EafNotes notes,
               std::vector<Span>& spans) {
  const std::string at = "@" + a.annotator;
  if (a.contact_frame) {
    spans.push_back({"contact" + at, times.begin_of(*a.contact_frame),
                     times.end_of(*a.contact_frame), "contact"});
  }
  if (a.hand_a || a.hand_b) {
    spans.push_back({"hands" + at, 0, times.end_ms, hand_letter(a.hand_a) + hand_letter(a.hand_b)});
  }
  if (a.flags) spans.push_back({"flags" + at, 0, times.end_ms, annotate::flags_text(a.flags)});
  if (a.trim_start || a.trim_end) {
    const char* value = a.trim_start && a.trim_end ? "kept"
                        : a.trim_start             ? "kept from"
                                                   : "kept until";
    spans.push_back({"trim" + at, a.trim_start ? times.begin_of(*a.trim_start) : 0,
                     a.trim_end ? times.end_of(*a.trim_end) : times.end_ms, value});
  }
  if (a.accepted || a.adjudicated) {
    std::string value = !a.accepted ? "undecided" : *a.accepted ? "accepted" : "rejected";
    if (a.adjudicated) value += " adjudicated";
    spans.push_back({"review" + at, 0, times.end_ms, value});
  }
  if (notes == EafNotes::Carried && !a.note.empty())
    spans.push_back({"note" + at, 0, times.end_ms, a.note});
}

void write_document(const std::filesystem::path& path, const Take& take,
                    const std::vector<Annotation>& annotations, const FrameTimes& times,
                    EafNotes notes) {
  XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  XMLElement* root = doc.NewElement("ANNOTATION_DOCUMENT");
  doc.InsertEndChild(root);
  root->SetAttribute("AUTHOR", annotations.size() == 1 ? annotations[0].annotator.c_str() : "");
  root->SetAttribute("DATE", utc_now_iso().c_str());
  root->SetAttribute("FORMAT", "3.0");
  root->SetAttribute("VERSION", "3.0");
  root->SetAttribute("xmlns:xsi", "http://www.w3.org/2001/XMLSchema-instance");
  root->SetAttribute("xsi:noNamespaceSchemaLocation", "http://www.mpi.nl/tools/elan/EAFv3.0.xsd");

  XMLElement* header = root->InsertNewChildElement("HEADER");
  header->SetAttribute("MEDIA_FILE", "");
  header->SetAttribute("TIME_UNITS", "milliseconds");
  const std::string media = file_stem(take) + ".mp4";
  XMLElement* descriptor = header->InsertNewChildElement("MEDIA_DESCRIPTOR");
  descriptor->SetAttribute("MEDIA_URL", ("file:///" + media).c_str());
  descriptor->SetAttribute("MIME_TYPE", "video/mp4");
  descriptor->SetAttribute("RELATIVE_MEDIA_URL", ("./" + media).c_str());
  XMLElement* property = header->InsertNewChildElement("PROPERTY");
  property->SetAttribute("NAME", kEafTakeProperty);
  property->SetText(take.key.c_str());
  if (notes == EafNotes::LeftOut) {
    XMLElement* left_out = header->InsertNewChildElement("PROPERTY");
    left_out->SetAttribute("NAME", kEafNotesProperty);
    left_out->SetText(kEafNotesLeftOut);
  }

  std::vector<Span> spans;
  for (const Annotation& a : annotations) add_spans(a, times, notes, spans);
  // One time slot per annotation end, in time order, as ELAN writes them.
  std::vector<std::pair<long long, std::size_t>> slots;  // (ms, 2 x span + end)
  for (std::size_t s = 0; s < spans.size(); ++s) {
    slots.push_back({spans[s].begin_ms, 2 * s});
    slots.push_back({spans[s].end_ms, 2 * s + 1});
  }
  std::stable_sort(slots.begin(), slots.end(),
                   [](const auto& l, const auto& r) { return l.first < r.first; });
  std::vector<std::string> slot_id(slots.size());
  XMLElement* order = root->InsertNewChildElement("TIME_ORDER");
  for (std::size_t k = 0; k < slots.size(); ++k) {
    slot_id[slots[k].second] = "ts" + std::to_string(k + 1);
    XMLElement* slot = order->InsertNewChildElement("TIME_SLOT");
    slot->SetAttribute("TIME_SLOT_ID", slot_id[slots[k].second].c_str());
    slot->SetAttribute("TIME_VALUE", static_cast<int64_t>(slots[k].first));
  }

  auto add_tier = [&](const std::string& id, const std::string& annotator) {
    XMLElement* tier = root->InsertNewChildElement("TIER");
    tier->SetAttribute("LINGUISTIC_TYPE_REF", "pairlab");
    tier->SetAttribute("TIER_ID", id.c_str());
    if (!annotator.empty()) tier->SetAttribute("ANNOTATOR", annotator.c_str());
    return tier;
  };
  int next_id = 1;
  for (const Annotation& a : annotations) {
    for (const char* kind : kEafTiers) {
      const std::string id = std::string(kind) + "@" + a.annotator;
      XMLElement* tier = add_tier(id, a.annotator);
      for (std::size_t s = 0; s < spans.size(); ++s) {
        if (spans[s].tier != id) continue;
        XMLElement* aligned = tier->InsertNewChildElement("ANNOTATION")
                                  ->InsertNewChildElement("ALIGNABLE_ANNOTATION");
        aligned->SetAttribute("ANNOTATION_ID", ("a" + std::to_string(next_id++)).c_str());
        aligned->SetAttribute("TIME_SLOT_REF1", slot_id[2 * s].c_str());
        aligned->SetAttribute("TIME_SLOT_REF2", slot_id[2 * s + 1].c_str());
        aligned->InsertNewChildElement("ANNOTATION_VALUE")->SetText(spans[s].value.c_str());
      }
    }
  }
  if (annotations.empty()) {
    for (const char* kind : kEafTiers) add_tier(kind, "");
  }
  XMLElement* type = root->InsertNewChildElement("LINGUISTIC_TYPE");
  type->SetAttribute("GRAPHIC_REFERENCES", "false");
  type->SetAttribute("LINGUISTIC_TYPE_ID", "pairlab");
  type->SetAttribute("TIME_ALIGNABLE", "true");
  // Not doc.SaveFile: it ignores what fwrite and fclose say, so a full disk gave empty files
  // and "exported". The text is printed into memory and written with every write checked.
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  OutputFile out(path);
  out.write(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
  out.close();
}

}  // namespace

EafExportReport export_eaf(const Study& study, const std::filesystem::path& folder,
                           const std::optional<std::vector<Id>>& ids, const Progress& progress,
                           EafNotes notes) {
  const std::vector<Take> takes = takes_to_export(study, ids);
  EafExportReport report;
  write_export_folder(folder, {}, [&](const std::filesystem::path& out) {
    std::set<std::string> names;
    for (const Take& t : takes) {
      std::set<std::string> annotators;
      for (const auto& a : study.annotation_history(t.id)) annotators.insert(a.annotator);
      std::vector<Annotation> current;
      for (const auto& who : annotators) current.push_back(*study.current_annotation(t.id, who));
      std::string stem = file_stem(t);
      if (!names.insert(stem).second) stem += "-" + std::to_string(t.id);
      write_document(out / (stem + ".eaf"), t, current, FrameTimes(study.frames(t.id), t.fps),
                     notes);
      ++report.takes;
      report.annotations += static_cast<int>(current.size());
      report_progress(progress, report.takes, static_cast<int>(takes.size()));
    }
  });
  return report;
}

}  // namespace pairlab::formats
