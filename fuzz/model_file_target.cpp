#include <cstring>
#include <string>
#include <vector>

#include "fuzz/targets.h"
#include "trainer/generator.h"
#include "trainer/model_file.h"

namespace pairlab::fuzz {
namespace {

std::uint32_t fnv1a(const unsigned char* data, std::size_t n) {
  std::uint32_t h = 2166136261u;
  for (std::size_t k = 0; k < n; ++k) {
    h ^= data[k];
    h *= 16777619u;
  }
  return h;
}

// The documented layout (trainer/model_file.h) around a description and numbers.
std::vector<unsigned char> framed(const std::uint8_t* data, std::size_t size) {
  const auto* end = static_cast<const std::uint8_t*>(std::memchr(data, 0, size));
  const std::size_t json = end ? static_cast<std::size_t>(end - data) : size;
  const std::size_t rest = end ? size - json - 1 : 0;
  const std::size_t numbers = rest / 4;
  std::vector<unsigned char> out(40 + json + 4 * numbers);
  std::memcpy(out.data(), "PAIRLABM", 8);
  const std::uint32_t version = 1, header = 40;
  const std::uint64_t json_size = json, float_count = numbers;
  std::memcpy(out.data() + 8, &version, 4);
  std::memcpy(out.data() + 12, &header, 4);
  std::memcpy(out.data() + 16, &json_size, 8);
  std::memcpy(out.data() + 24, &float_count, 8);
  if (json) std::memcpy(out.data() + 40, data, json);
  if (numbers) std::memcpy(out.data() + 40 + json, end + 1, 4 * numbers);
  const std::uint32_t sum = fnv1a(out.data() + 40, out.size() - 40);
  std::memcpy(out.data() + 32, &sum, 4);
  return out;
}

}  // namespace

void model_file(const std::uint8_t* data, std::size_t size) {
  using namespace pairlab::trainer;
  if (size == 0) return;
  const std::vector<unsigned char> bytes =
      data[0] & 1 ? framed(data + 1, size - 1) : std::vector<unsigned char>(data + 1, data + size);
  Model model;
  try {
    model = deserialize_model(bytes, "fuzz.plm");
  } catch (const ModelFileError&) {
    return;
  }
  // What the reader accepts must be safe to generate with.
  Generator generator(model);
  Pose pose(model.joints());
  generator.reset_at(Eigen::Vector3f::Zero());
  for (int k = 0; k < 3; ++k) (void)generator.step(pose);
}

}  // namespace pairlab::fuzz
