#include "formats/ntu_file.h"

#include <charconv>
#include <stdexcept>
#include <string>
#include <string_view>

#include "dataset/csv_text.h"
#include "dataset/input_file.h"
#include "dataset/number_text.h"
#include "dataset/plausibility.h"
#include "formats/format_error.h"

namespace pairlab::formats {
namespace {

constexpr int kBodyFields = 10;   // bodyID clippedEdges 4 x hand, restricted, lean x y, state
constexpr int kJointFields = 12;  // x y z depthX depthY colorX colorY orientation wxyz, state
constexpr long long kMostFrames = 10000000;
constexpr long long kMostBodies = 6;  // a Kinect v2 tracks at most six

class Lines {
 public:
  explicit Lines(const std::filesystem::path& path) : in_(path), name_(path.filename().string()) {
    if (!in_.is_open()) throw FormatError(name_, 0, in_.problem());
  }
  // The next line split at white space; throws when the file ends first.
  const std::vector<std::string_view>& next(const char* expected) {
    while (true) {
      if (!get_line()) {
        throw FormatError(
            name_, line_,
            "the file ends early: " + std::string(expected) + " expected after this line");
      }
      ++line_;
      split();
      if (!fields_.empty()) return fields_;
    }
  }
  bool only_blank_left() {
    while (get_line()) {
      ++line_;
      split();
      if (!fields_.empty()) return false;
    }
    return true;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw FormatError(name_, line_, message);
  }
  long long count(const char* what, long long most) {
    const auto& f = next(what);
    if (f.size() != 1) fail(std::string("expected ") + what + ", found " + quoted());
    std::string problem;
    const auto v = read_whole_cell(f[0], &problem);
    if (!v) fail(problem + " (" + what + " expected)");
    if (*v < 0 || *v > most) fail(shown_number_text(f[0]) + " is not " + what);
    return *v;
  }
  // The line as a message shows it: control characters (a NUL byte) escaped, never cutting
  // the message short.
  std::string quoted() const { return shown_number_text(text_); }
  double number(std::string_view field) const {
    std::string problem;
    const auto v = read_number_cell(field, &problem);
    if (!v) fail(problem);
    return *v;
  }

 private:
  void split() {
    fields_.clear();
    std::string_view rest(text_);
    while (true) {
      const auto start = rest.find_first_not_of(" \t\r");
      if (start == std::string_view::npos) break;
      rest.remove_prefix(start);
      const auto end = rest.find_first_of(" \t\r");
      fields_.push_back(rest.substr(0, end));
      if (end == std::string_view::npos) break;
      rest.remove_prefix(end);
    }
  }

  bool get_line() {
    try {
      return in_.read_line(text_);
    } catch (const std::runtime_error& e) {
      fail(e.what());
    }
  }

  InputFile in_;
  std::string name_;
  std::string text_;
  std::vector<std::string_view> fields_;
  int line_ = 0;
};

NtuBody read_body(Lines& lines) {
  NtuBody body;
  {
    const auto& f = lines.next("a body line");
    if (static_cast<int>(f.size()) != kBodyFields) {
      lines.fail("a body line has " + std::to_string(kBodyFields) + " fields, this one " +
                 std::to_string(f.size()));
    }
    const auto id = read_unsigned_number(f[0]);
    if (!id) lines.fail(shown_number_text(f[0]) + " is not a body id");
    body.id = *id;
    for (int i = 1; i < kBodyFields; ++i) lines.number(f[i]);
  }
  const long long joints = lines.count("a joint count", 1000);
  if (joints != kNtuJoints) {
    lines.fail("the body has " + std::to_string(joints) + " joints; Kinect v2 skeletons have " +
               std::to_string(kNtuJoints));
  }
  body.pose = Pose(kNtuJoints);
  for (int j = 0; j < kNtuJoints; ++j) {
    const auto& f = lines.next("a joint line");
    if (static_cast<int>(f.size()) != kJointFields) {
      lines.fail("a joint line has " + std::to_string(kJointFields) + " fields, this one " +
                 std::to_string(f.size()));
    }
    const auto state = read_whole_number(f[kJointFields - 1]);
    if (!state || *state < 0 || *state > 2) {
      lines.fail(shown_number_text(f[kJointFields - 1]) +
                 " is not a tracking state (0 not tracked, 1 inferred, 2 tracked)");
    }
    body.pose.state[j] = static_cast<JointState>(*state);
    for (int c = 0; c < 3; ++c) {
      std::string problem;
      const auto v = read_float_cell(f[c], &problem);
      if (!v) lines.fail(problem);
      // A joint not tracked is stored without its coordinates: only the others must be
      // plausible (dataset/plausibility.h).
      if (body.pose.known(j)) {
        if (std::string why = coordinate_problem(*v); !why.empty()) {
          static const char* const kAxis[] = {"x", "y", "z"};
          lines.fail("joint " + std::to_string(j + 1) + " " + kAxis[c] + ": " + why);
        }
      }
      body.pose.position(c, j) = *v;
    }
    for (int i = 3; i < kJointFields - 1; ++i) lines.number(f[i]);
  }
  return body;
}

// The shortest text always fits 32 characters; checked all the same, so a buffer is never
// written unfilled.
template <typename T>
void write_shortest(std::ostream& out, T v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  if (ec != std::errc{}) throw StudyError("a number cannot be written as text");
  out.write(buffer, end - buffer);
}

void write_number(std::ostream& out, double v) {
  write_shortest(out, v);
}

void write_float(std::ostream& out, float v) {
  write_shortest(out, v);
}

}  // namespace

std::vector<NtuFrame> read_ntu_file(const std::filesystem::path& path) {
  Lines lines(path);
  const long long frame_count = lines.count("the frame count", kMostFrames);
  std::vector<NtuFrame> frames(static_cast<std::size_t>(frame_count));
  for (auto& frame : frames) {
    const long long bodies = lines.count("a body count", kMostBodies);
    for (long long b = 0; b < bodies; ++b) frame.bodies.push_back(read_body(lines));
  }
  if (!lines.only_blank_left()) {
    lines.fail("text after the last of the " + std::to_string(frame_count) + " frames");
  }
  return frames;
}

void write_ntu_frame(std::ostream& out, const NtuFrame& frame) {
  // Nominal Kinect v2 intrinsics (depth 512 x 424, colour 1920 x 1080); the colour camera's
  // offset from the depth camera is not modelled.
  constexpr double kDepthF = 365.5, kDepthCx = 256.0, kDepthCy = 212.0;
  constexpr double kColorF = 1081.4, kColorCx = 960.0, kColorCy = 540.0;
  out << frame.bodies.size() << '\n';
  for (const NtuBody& body : frame.bodies) {
    out << body.id << " 0 0 0 0 0 0 0 0 2\n" << kNtuJoints << '\n';
    for (int j = 0; j < kNtuJoints; ++j) {
      const bool known = body.pose.known(j);
      const float x = known ? body.pose.position(0, j) : 0.0f;
      const float y = known ? body.pose.position(1, j) : 0.0f;
      const float z = known ? body.pose.position(2, j) : 0.0f;
      write_float(out, x);
      out << ' ';
      write_float(out, y);
      out << ' ';
      write_float(out, z);
      const double ux = z > 0 ? x / z : 0.0, uy = z > 0 ? y / z : 0.0;
      for (double v : {kDepthCx + kDepthF * ux, kDepthCy - kDepthF * uy, kColorCx + kColorF * ux,
                       kColorCy - kColorF * uy}) {
        out << ' ';
        write_number(out, static_cast<float>(v));
      }
      out << " 0 0 0 0 " << static_cast<int>(body.pose.state[j]) << '\n';
    }
  }
}

}  // namespace pairlab::formats
