#include "formats/export_takes.h"

#include <cctype>

namespace pairlab::formats {

std::vector<Take> takes_to_export(const Study& study, const std::optional<std::vector<Id>>& ids) {
  if (ids) {
    std::vector<Take> takes;
    for (Id id : *ids) takes.push_back(study.take(id));
    return takes;
  }
  TakeFilter filter;
  filter.status = TakeStatus::Complete;
  return study.takes(filter);
}

ExportChoice choose_export_takes(const Study& study, const std::optional<std::vector<Id>>& ids,
                                 bool include_interrupted) {
  ExportChoice choice;
  choice.takes = ids;
  if (ids) return choice;
  std::vector<Id> chosen;
  for (const Take& t : study.takes()) {  // generated takes are not the study's own
    if (t.status == TakeStatus::Recording) {
      ++choice.recording_left_out;
    } else if (t.status == TakeStatus::Interrupted) {
      if (include_interrupted) {
        ++choice.interrupted_included;
        chosen.push_back(t.id);
      } else {
        ++choice.interrupted_left_out;
      }
    } else {
      chosen.push_back(t.id);
    }
  }
  if (choice.interrupted_included > 0) choice.takes = chosen;
  return choice;
}

std::string left_out_text(const ExportChoice& choice) {
  const auto takes = [](int n) { return std::to_string(n) + (n == 1 ? " take" : " takes"); };
  std::string text;
  if (choice.interrupted_included) {
    text += "; " + std::to_string(choice.interrupted_included) + " of them interrupted";
  }
  if (choice.interrupted_left_out) {
    text += "; " + std::to_string(choice.interrupted_left_out) +
            (choice.interrupted_left_out == 1 ? " interrupted take" : " interrupted takes") +
            " left out";
  }
  if (choice.recording_left_out) {
    text += "; " + takes(choice.recording_left_out) + " still being recorded left out";
  }
  return text;
}

std::map<Id, std::string> participant_codes(const Study& study) {
  std::map<Id, std::string> codes;
  for (const auto& p : study.participants()) codes[p.id] = p.code;
  return codes;
}

std::string file_stem(const Take& take) {
  return safe_name(take.key);
}

std::string safe_name(const std::string& name) {
  std::string stem = name;
  for (char& c : stem) {
    const auto u = static_cast<unsigned char>(c);
    if (!std::isalnum(u) && c != '-' && c != '_' && c != '.') c = '_';
  }
  if (stem.empty() || stem[0] == '.') stem = "take" + stem;  // never hidden, "." or ".."
  return stem;
}

}  // namespace pairlab::formats
