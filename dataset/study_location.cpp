#include "dataset/study_location.h"

#include <libpq-fe.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <memory>

#include "dataset/study.h"

namespace pairlab {
namespace {

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

// Connection options that are secrets: a password, or the one of an SSL key.
bool is_secret(const char* keyword) {
  return std::strcmp(keyword, "password") == 0 || std::strcmp(keyword, "sslpassword") == 0;
}

using Options = std::unique_ptr<PQconninfoOption, decltype(&PQconninfoFree)>;

// libpq's own reading of `text` (a URI, or `host=... dbname=...`), which is what it would
// connect with: userinfo, percent-encoded keywords and the keyword form are all the same to
// it. Nothing when libpq cannot read it. Its error message is dropped: it quotes the text.
// The scheme in lower case: PairLab takes POSTGRESQL:// as a server, as the URI standard says
// schemes are case-insensitive, but libpq reads only the lower-case spelling.
std::string with_lower_scheme(const std::string& text) {
  const auto end = text.find("://");
  if (end == std::string::npos || !StudyLocation::is_server_text(text)) return text;
  return lower(text.substr(0, end)) + text.substr(end);
}

Options libpq_options(const std::string& text) {
  char* error = nullptr;
  Options options(PQconninfoParse(with_lower_scheme(text).c_str(), &error), &PQconninfoFree);
  if (error) PQfreemem(error);
  return options;
}

bool has_secret(const PQconninfoOption* options) {
  for (const auto* o = options; o && o->keyword; ++o) {
    if (is_secret(o->keyword) && o->val) return true;
  }
  return false;
}

// A keyword connection string (`host=lab dbname=pairlab`) rather than a file name.
bool looks_like_keywords(const std::string& text) {
  return text.find('=') != std::string::npos && libpq_options(text) != nullptr;
}

// The location as libpq read it, less its secrets: postgresql://user@host:port/dbname?...
std::string without_secrets(const PQconninfoOption* options) {
  std::string user, host, port, dbname, query;
  for (const auto* o = options; o && o->keyword; ++o) {
    if (!o->val || is_secret(o->keyword)) continue;
    const std::string key = o->keyword;
    if (key == "user") {
      user = o->val;
    } else if (key == "host" || key == "hostaddr") {
      if (host.empty()) host = o->val;
    } else if (key == "port") {
      port = o->val;
    } else if (key == "dbname") {
      dbname = o->val;
    } else {
      query += (query.empty() ? "?" : "&") + key + "=" + o->val;
    }
  }
  return "postgresql://" + (user.empty() ? "" : user + "@") + host +
         (port.empty() ? "" : ":" + port) + "/" + dbname + query;
}

constexpr const char* kPasswordRefused =
    "the study location carries a password; put it in ~/.pgpass (or the file PGPASSFILE "
    "names) and give the location without it";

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
    // libpq would read a keyword form too: one with a password is refused, not kept as a name.
    if (looks_like_keywords(text) && has_secret(libpq_options(text).get())) {
      throw StudyError(kPasswordRefused);
    }
    location.file_ = text;
    return location;
  }
  const Options options = libpq_options(text);
  if (!options) {
    throw StudyError(
        "the study location starts with postgresql:// but libpq cannot read it as a URI (see "
        "docs/server.md for its form; a password belongs in ~/.pgpass, never in the location)");
  }
  if (has_secret(options.get())) throw StudyError(kPasswordRefused);
  location.kind_ = Kind::Server;
  location.uri_ = with_lower_scheme(text);
  return location;
}

std::string printable_location(const std::string& text) {
  const bool server = StudyLocation::is_server_text(text);
  if (!server && !looks_like_keywords(text)) return text;
  const Options options = libpq_options(text);
  if (!options) return "a postgresql:// location libpq cannot read (not shown)";
  if (!has_secret(options.get())) return text;
  return without_secrets(options.get()) + " (its password not shown)";
}

}  // namespace pairlab
