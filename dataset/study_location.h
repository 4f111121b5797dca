// Where a study is: a `.pairlab` file, or a database on a PostgreSQL server named by a
// `postgresql://` URI in libpq's conventions (host, port, dbname, user, and options such as
// `service=lab` for ~/.pg_service.conf). A password never appears in a location: libpq reads
// it from ~/.pgpass or PGPASSFILE, so it is never on a command line, in the studio's recent
// list or in a study, and a location carrying one is refused, however it is spelt: libpq's own
// parser (PQconninfoParse) reads the location, so `user:pw@`, `?password=`, `?pass%77ord=`,
// `sslpassword` and the keyword form `host=... password=...` are all seen.
#pragma once

#include <filesystem>
#include <string>

namespace pairlab {

class StudyLocation {
 public:
  enum class Kind { File, Server };

  // Implicit, and parsed as parse() does: a path that spells a postgresql:// URI is the server
  // study (Study::open and create take a path and read it the same way).
  StudyLocation(const std::filesystem::path& file);  // NOLINT(google-explicit-constructor)
  StudyLocation(const char* text);                   // NOLINT(google-explicit-constructor)
  StudyLocation(const std::string& text);            // NOLINT(google-explicit-constructor)

  // "postgresql://..." or "postgres://..." is a server, anything else a file path. Throws
  // StudyError for a server location that carries a password.
  static StudyLocation parse(const std::string& text);
  static bool is_server_text(const std::string& text);

  Kind kind() const { return kind_; }
  bool is_server() const { return kind_ == Kind::Server; }
  const std::filesystem::path& file() const { return file_; }  // File only
  const std::string& uri() const { return uri_; }              // Server only
  // What messages name: the path or the URI (which never holds a password: parse refuses it).
  std::string text() const { return is_server() ? uri_ : file_.string(); }

 private:
  StudyLocation() = default;
  Kind kind_ = Kind::File;
  std::filesystem::path file_;
  std::string uri_;
};

// A location as it may be shown or stored anywhere (an error line, `info`, the studio's status
// bar and settings), also one that parse() refuses: a file path or a server URI without a
// secret as given; one with a password rebuilt from libpq's reading without it; one libpq
// cannot read not shown at all (it may hold anything). The one function for every place a
// location is shown.
std::string printable_location(const std::string& text);

}  // namespace pairlab
