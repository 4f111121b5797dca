#include "dataset/csv_text.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>

namespace pairlab {
namespace {

std::string error_text(const std::string& file, int line, const std::string& column,
                       const std::string& message) {
  std::string where = file;
  if (line > 0) where += " line " + std::to_string(line);
  if (!column.empty()) where += ", column " + column;
  return where + ": " + message;
}

template <typename T>
std::optional<T> parse_number(std::string_view text) {
  text = trim(text);
  if (text.empty()) return std::nullopt;
  T value{};
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) return std::nullopt;
  }
  return value;
}

template <typename T>
bool out_of_range(std::string_view text) {
  text = trim(text);
  T value{};
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc::result_out_of_range && ptr == text.data() + text.size();
}

}  // namespace

std::string number_problem(std::string_view text, bool as_float, const std::string& what) {
  const bool range = as_float ? out_of_range<float>(text) : out_of_range<double>(text);
  return "'" + std::string(text) + "' " +
         (range ? "is out of range for " + what : std::string("is not a number"));
}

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

std::optional<float> parse_float(std::string_view text) {
  return parse_number<float>(text);
}
std::optional<double> parse_double(std::string_view text) {
  return parse_number<double>(text);
}
std::optional<long long> parse_integer(std::string_view text) {
  return parse_number<long long>(text);
}

// ---- reader ---------------------------------------------------------------------------

CsvReader::CsvReader(const std::filesystem::path& path, std::string name)
    : in_(path, std::ios::binary), name_(std::move(name)), buffer_(1 << 20) {
  if (!in_) throw CsvError(name_, 0, "", "cannot open " + path.string());
  // A UTF-8 byte order mark (spreadsheet programs write one) is not part of the first column.
  if (peek() == 0xEF) {
    const std::size_t start = pos_;
    if (get() == 0xEF && get() == 0xBB && get() == 0xBF) return;
    pos_ = start;
  }
}

int CsvReader::peek() {
  if (pos_ == end_) {
    in_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    end_ = static_cast<std::size_t>(in_.gcount());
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

constexpr std::size_t kWriteChunk = 1 << 20;

std::string system_error_text() {
  return std::strerror(errno);
}

}  // namespace

CsvWriter::CsvWriter(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
  if (fd_ < 0) throw StudyError("cannot write " + path.string() + ": " + system_error_text());
  buffer_.reserve(kWriteChunk + 4096);
}

CsvWriter::~CsvWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void CsvWriter::flush() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw StudyError("writing " + path_.string() + " failed: " + system_error_text());
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void CsvWriter::separator() {
  if (!first_) buffer_.push_back(',');
  first_ = false;
}

void CsvWriter::field(std::string_view raw) {
  separator();
  const std::string text = escape_cell(raw);
  const bool quote = text.find_first_of(",\"\r\n") != std::string::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) {
    buffer_ += text;
    return;
  }
  buffer_.push_back('"');
  for (char c : text) {
    if (c == '"') buffer_.push_back('"');
    buffer_.push_back(c);
  }
  buffer_.push_back('"');
}

// std::to_chars without a precision gives the shortest text that reads back bit-identical.
void CsvWriter::field(float value) {
  separator();
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  buffer_.append(text, result.ptr);
}

void CsvWriter::field(double value) {
  separator();
  char text[40];
  const auto result = std::to_chars(text, text + sizeof text, value);
  buffer_.append(text, result.ptr);
}

void CsvWriter::field(long long value) {
  separator();
  char text[24];
  const auto result = std::to_chars(text, text + sizeof text, value);
  buffer_.append(text, result.ptr);
}

void CsvWriter::empty() {
  separator();
}

void CsvWriter::end_row() {
  buffer_.push_back('\n');
  first_ = true;
  if (buffer_.size() >= kWriteChunk) flush();
}

void CsvWriter::close() {
  flush();
  if (::fsync(fd_) != 0) {
    throw StudyError("writing " + path_.string() + " failed: " + system_error_text());
  }
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    throw StudyError("writing " + path_.string() + " failed: " + system_error_text());
  }
}

}  // namespace pairlab
