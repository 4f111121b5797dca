#include "dataset/csv_text.h"

#include <charconv>
#include <cmath>
#include <map>

#include "dataset/number_text.h"

namespace pairlab {
namespace {

std::string error_text(const std::string& file, int line, const std::string& column,
                       const std::string& message) {
  std::string where = file;
  if (line > 0) where += " line " + std::to_string(line);
  if (!column.empty()) where += ", column " + column;
  return where + ": " + message;
}

}  // namespace

CsvError::CsvError(std::string file, int line, std::string column, const std::string& message)
    : StudyError(error_text(file, line, column, message)),
      file_(std::move(file)),
      line_(line),
      column_(std::move(column)) {}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

namespace {

template <typename T>
std::optional<T> refused(std::string_view text, const std::string& why, std::string* problem) {
  if (problem != nullptr) *problem = shown_number_text(text) + " " + why;
  return std::nullopt;
}

}  // namespace

std::optional<double> read_number_cell(std::string_view text, std::string* problem) {
  text = trim(text);
  std::string why;
  if (auto value = read_real_number(text, &why)) return value;
  return refused<double>(text, why, problem);
}

std::optional<float> read_float_cell(std::string_view text, std::string* problem) {
  text = trim(text);
  if (std::string why = real_number_problem(text); !why.empty()) {
    return refused<float>(text, why, problem);
  }
  float value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || !std::isfinite(value)) {
    return refused<float>(text, "is too large or too small for a 32-bit float", problem);
  }
  return value;
}

std::optional<long long> read_whole_cell(std::string_view text, std::string* problem) {
  text = trim(text);
  std::string why;
  if (auto value = read_whole_number(text, &why)) return static_cast<long long>(*value);
  return refused<long long>(text, why, problem);
}

// ---- reader ---------------------------------------------------------------------------

CsvReader::CsvReader(const std::filesystem::path& path, std::string name)
    : file_(path), name_(std::move(name)), buffer_(1 << 20) {
  if (!file_.is_open()) throw CsvError(name_, 0, "", file_.problem());
  // A UTF-8 byte order mark (spreadsheet programs write one) is not part of the first column.
  if (peek() == 0xEF) {
    const std::size_t start = pos_;
    if (get() == 0xEF && get() == 0xBB && get() == 0xBF) return;
    pos_ = start;
  }
}

int CsvReader::peek() {
  if (pos_ == end_) {
    try {
      end_ = file_.read(buffer_.data(), buffer_.size());
    } catch (const std::runtime_error& e) {
      throw CsvError(name_, line_, "", e.what());
    }
    pos_ = 0;
    if (end_ == 0) return -1;
  }
  return static_cast<unsigned char>(buffer_[pos_]);
}

int CsvReader::get() {
  const int c = peek();
  if (c >= 0) ++pos_;
  return c;
}

bool CsvReader::next(std::vector<std::string>& fields) {
  std::size_t count = 0;
  const auto field = [&]() -> std::string& {
    if (fields.size() <= count) fields.emplace_back();
    std::string& f = fields[count];
    f.clear();
    return f;
  };
  while (true) {
    // Skip blank lines between records.
    while (peek() == '\r' || peek() == '\n') {
      if (get() == '\n') ++line_;
    }
    if (peek() < 0) return false;
    record_line_ = line_;
    count = 0;
    while (true) {
      std::string& f = field();
      ++count;
      if (peek() == '"') {
        get();
        const int quote_line = line_;
        while (true) {
          const int c = get();
          if (c < 0) {
            throw CsvError(name_, quote_line, "",
                           "a quoted field is not closed before the end of the file");
          }
          if (c == '"') {
            if (peek() == '"') {
              get();
              f.push_back('"');
              continue;
            }
            break;
          }
          if (c == '\n') ++line_;
          f.push_back(static_cast<char>(c));
        }
        const int after = peek();
        if (after != ',' && after != '\n' && after != '\r' && after >= 0) {
          throw CsvError(name_, line_, "",
                         "text after the closing quote of field " + std::to_string(count) +
                             (quote_line != line_
                                  ? " (its quote opened on line " + std::to_string(quote_line) + ")"
                                  : std::string()));
        }
      } else {
        while (true) {
          const int c = peek();
          if (c < 0 || c == ',' || c == '\n' || c == '\r') break;
          f.push_back(static_cast<char>(get()));
        }
      }
      const int c = get();
      if (c == ',') continue;
      if (c == '\r' && peek() == '\n') get();
      if (c == '\n' || c == '\r') ++line_;
      break;
    }
    fields.resize(count);
    return true;
  }
}

// ---- header ---------------------------------------------------------------------------

CsvHeader::CsvHeader(const CsvReader& reader, std::vector<std::string> names)
    : file_(reader.name()), names_(std::move(names)) {
  std::map<std::string, int> seen;
  for (std::size_t i = 0; i < names_.size(); ++i) {
    names_[i] = std::string(trim(names_[i]));
    if (!names_[i].empty() && !seen.emplace(names_[i], static_cast<int>(i)).second) {
      throw CsvError(file_, reader.line(), names_[i], "the column appears twice in the header");
    }
  }
}

std::optional<int> CsvHeader::find(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

int CsvHeader::require(const std::string& name) const {
  if (auto index = find(name)) return *index;
  throw CsvError(file_, 1, name, "required column '" + name + "' is missing from the header");
}

// ---- writer ---------------------------------------------------------------------------

std::string escape_cell(std::string_view text) {
  if (!text.empty() && std::string_view("=+-@\t\r'").find(text.front()) != std::string_view::npos) {
    return "'" + std::string(text);
  }
  return std::string(text);
}

std::string_view unescape_cell(std::string_view text) {
  if (!text.empty() && text.front() == '\'') text.remove_prefix(1);
  return text;
}

namespace {

constexpr std::size_t kRowsChunk = 1 << 20;

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& path) : file_(path) {
  row_.reserve(kRowsChunk + 4096);
}

void CsvWriter::separator() {
  if (!first_) row_.push_back(',');
  first_ = false;
}

void CsvWriter::field(std::string_view raw) {
  separator();
  const std::string text = escape_cell(raw);
  const bool quote = text.find_first_of(",\"\r\n") != std::string::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) {
    row_ += text;
    return;
  }
  row_.push_back('"');
  for (char c : text) {
    if (c == '"') row_.push_back('"');
    row_.push_back(c);
  }
  row_.push_back('"');
}

// std::to_chars without a precision gives the shortest text that reads back bit-identical.
void CsvWriter::field(float value) {
  separator();
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  row_.append(text, result.ptr);
}

void CsvWriter::field(double value) {
  separator();
  char text[40];
  const auto result = std::to_chars(text, text + sizeof text, value);
  row_.append(text, result.ptr);
}

void CsvWriter::field(long long value) {
  separator();
  char text[24];
  const auto result = std::to_chars(text, text + sizeof text, value);
  row_.append(text, result.ptr);
}

void CsvWriter::empty() {
  separator();
}

void CsvWriter::end_row() {
  row_.push_back('\n');
  first_ = true;
  if (row_.size() >= kRowsChunk) {
    file_.write(row_);
    row_.clear();
  }
}

void CsvWriter::close() {
  file_.write(row_);
  row_.clear();
  file_.close();
}

}  // namespace pairlab
