// The text layer of PairLab CSV: an RFC 4180 reader (quoted fields, "" inside quotes, line
// breaks inside quotes, CRLF or LF, an optional UTF-8 byte order mark), a writer that quotes
// only when needed and escapes text a spreadsheet would evaluate, and exact number
// conversions (shortest text that reads back to the same float or double, so export then
// import is bit-identical).
#pragma once

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/study.h"

namespace pairlab {

// A refusal of a CSV folder, naming file, line (1-based; 0 when about the whole file) and
// column (empty when about the whole row or file).
class CsvError : public StudyError {
 public:
  CsvError(std::string file, int line, std::string column, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& column() const { return column_; }

 private:
  std::string file_;
  int line_;
  std::string column_;
};

class CsvReader {
 public:
  // `name` is how errors call the file, e.g. "frames.csv".
  CsvReader(const std::filesystem::path& path, std::string name);
  // Reads the next record into `fields`; false at the end. Blank lines are skipped.
  bool next(std::vector<std::string>& fields);
  // Line on which the last record started.
  int line() const { return record_line_; }
  const std::string& name() const { return name_; }

 private:
  int get();
  int peek();

  std::ifstream in_;
  std::string name_;
  std::vector<char> buffer_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  int line_ = 1;
  int record_line_ = 0;
};

// The header of a file: column name -> field index.
class CsvHeader {
 public:
  CsvHeader(const CsvReader& reader, std::vector<std::string> names);
  std::optional<int> find(const std::string& name) const;
  int require(const std::string& name) const;  // throws CsvError naming the missing column
  const std::vector<std::string>& names() const { return names_; }

 private:
  std::string file_;
  std::vector<std::string> names_;
};

// A spreadsheet evaluates a cell that starts with = + - @, a tab or a carriage return (CSV
// injection), so text cells starting with one of those - or with the escape mark ' itself -
// are written with a ' in front; unescape_cell() takes exactly that one mark off again, so a
// round trip is lossless.
std::string escape_cell(std::string_view text);
std::string_view unescape_cell(std::string_view text);

// Writes a new file: refuses one that exists and never follows a symbolic link at `path`
// (O_EXCL | O_NOFOLLOW); close() makes the bytes durable (fsync) before it returns.
class CsvWriter {
 public:
  explicit CsvWriter(const std::filesystem::path& path);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  void field(std::string_view text);  // text cells: escaped (escape_cell) and quoted as needed
  void field(float value);
  void field(double value);
  void field(long long value);
  void empty();
  void end_row();
  void close();  // throws StudyError when the disk refused the data

 private:
  void separator();
  void flush();
  std::filesystem::path path_;
  int fd_ = -1;
  std::string buffer_;
  bool first_ = true;
};

// Number parsing for import. Surrounding spaces are allowed; anything else that is not the
// whole number is refused with nullopt. Non-finite values are refused.
std::optional<float> parse_float(std::string_view text);
std::optional<double> parse_double(std::string_view text);
std::optional<long long> parse_integer(std::string_view text);
std::string_view trim(std::string_view text);
// Why parse_float (as_float) or parse_double refused `text`: "'1e39' is out of range for
// WHAT" when it is a number too large (or too small) for the type, else "'abc' is not a number".
std::string number_problem(std::string_view text, bool as_float, const std::string& what);

}  // namespace pairlab
