// The text layer of PairLab CSV: an RFC 4180 reader (quoted fields, "" inside quotes, line
// breaks inside quotes, CRLF or LF, an optional UTF-8 byte order mark), a writer that quotes
// only when needed and escapes text a spreadsheet would evaluate, and exact number
// conversions (shortest text that reads back to the same float or double, so export then
// import is bit-identical).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "dataset/input_file.h"
#include "dataset/output_file.h"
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

  InputFile file_;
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

// Writes a new file (dataset/output_file.h: never an existing file nor through a link, every
// write checked); close() makes the bytes durable (fsync) before it returns.
class CsvWriter {
 public:
  explicit CsvWriter(const std::filesystem::path& path);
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
  OutputFile file_;
  std::string row_;
  bool first_ = true;
};

// Number cells for import, read by PairLab's one rule (dataset/number_text.h: decimal, no
// leading zero, no hex, no '+', finite) once the cell's surrounding spaces are trimmed.
// nullopt with `problem` saying why, the text shown escaped: "'0x10' is hexadecimal; write it
// in decimal". A float cell is read as a float directly, so export then import is bit-identical.
std::optional<double> read_number_cell(std::string_view text, std::string* problem);
std::optional<float> read_float_cell(std::string_view text, std::string* problem);
std::optional<long long> read_whole_cell(std::string_view text, std::string* problem);
std::string_view trim(std::string_view text);

}  // namespace pairlab
