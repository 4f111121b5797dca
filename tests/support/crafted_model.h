// Model files edited as someone from another lab could: the description or the numbers changed,
// then the header sizes and the FNV-1a checksum recomputed so only the contents are wrong. The
// layout is written out here from docs (trainer/model_file.h), not taken from the reader, so a
// reader that drifts from its documented format fails these tests.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pairlab::test_support {

struct ModelParts {
  nlohmann::json description;
  std::vector<float> numbers;
};

inline ModelParts split_model(const std::vector<unsigned char>& bytes) {
  std::uint64_t json_size = 0, float_count = 0;
  std::memcpy(&json_size, bytes.data() + 16, 8);
  std::memcpy(&float_count, bytes.data() + 24, 8);
  ModelParts parts;
  parts.description = nlohmann::json::parse(bytes.begin() + 40, bytes.begin() + 40 + json_size);
  parts.numbers.resize(float_count);
  std::memcpy(parts.numbers.data(), bytes.data() + 40 + json_size, float_count * sizeof(float));
  return parts;
}

// `text` replaces the description verbatim when given (for descriptions that are not objects).
inline std::vector<unsigned char> join_model(const ModelParts& parts,
                                             const std::string* text = nullptr) {
  const std::string json = text ? *text : parts.description.dump();
  std::vector<unsigned char> out(40 + json.size() + parts.numbers.size() * sizeof(float));
  std::memcpy(out.data(), "PAIRLABM", 8);
  const std::uint32_t version = 1, header = 40;
  const std::uint64_t json_size = json.size(), float_count = parts.numbers.size();
  std::memcpy(out.data() + 8, &version, 4);
  std::memcpy(out.data() + 12, &header, 4);
  std::memcpy(out.data() + 16, &json_size, 8);
  std::memcpy(out.data() + 24, &float_count, 8);
  std::memcpy(out.data() + 40, json.data(), json.size());
  if (!parts.numbers.empty()) {
    std::memcpy(out.data() + 40 + json.size(), parts.numbers.data(),
                parts.numbers.size() * sizeof(float));
  }
  std::uint32_t h = 2166136261u;
  for (std::size_t k = 40; k < out.size(); ++k) {
    h ^= out[k];
    h *= 16777619u;
  }
  std::memcpy(out.data() + 32, &h, 4);
  std::memset(out.data() + 36, 0, 4);
  return out;
}

inline std::vector<unsigned char> edit_model(const std::vector<unsigned char>& bytes,
                                             const std::function<void(ModelParts&)>& edit) {
  ModelParts parts = split_model(bytes);
  edit(parts);
  return join_model(parts);
}

}  // namespace pairlab::test_support
