#include "dataset/study_location.h"

#include <algorithm>
#include <cctype>

#include "dataset/study.h"

namespace pairlab {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// user:secret@host in the authority, or password=... among the options.
bool carries_password(const std::string& uri) {
  const auto scheme_end = uri.find("://");
  const auto authority_start = scheme_end == std::string::npos ? 0 : scheme_end + 3;
  const auto authority_end = uri.find_first_of("/?", authority_start);
  const std::string authority = uri.substr(authority_start, authority_end == std::string::npos
                                                                ? std::string::npos
                                                                : authority_end - authority_start);
  const auto at = authority.rfind('@');
  if (at != std::string::npos && authority.substr(0, at).find(':') != std::string::npos) {
    return true;
  }
  const auto query = uri.find('?');
  if (query == std::string::npos) return false;
  const std::string options = lower(uri.substr(query + 1));
  std::size_t start = 0;
  while (start <= options.size()) {
    const auto end = options.find('&', start);
    const std::string option = options.substr(start, end - start);
    if (option.rfind("password=", 0) == 0) return true;
    if (end == std::string::npos) break;
    start = end + 1;
  }
  return false;
}

}  // namespace

StudyLocation::StudyLocation(const std::filesystem::path& file)
    : StudyLocation(parse(file.string())) {}
StudyLocation::StudyLocation(const char* text) : StudyLocation(parse(text)) {}
StudyLocation::StudyLocation(const std::string& text) : StudyLocation(parse(text)) {}

bool StudyLocation::is_server_text(const std::string& text) {
  const std::string start = lower(text.substr(0, 13));
  return start.rfind("postgresql://", 0) == 0 || start.rfind("postgres://", 0) == 0;
}

StudyLocation StudyLocation::parse(const std::string& text) {
  StudyLocation location;
  if (!is_server_text(text)) {
    location.file_ = text;
    return location;
  }
  if (carries_password(text)) {
    throw StudyError(
        "the study location carries a password; put it in ~/.pgpass (or the file PGPASSFILE "
        "names) and give the location without it");
  }
  location.kind_ = Kind::Server;
  location.uri_ = text;
  return location;
}

}  // namespace pairlab
