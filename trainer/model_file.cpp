#include "trainer/model_file.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace pairlab::trainer {
namespace {

constexpr char kMagic[8] = {'P', 'A', 'I', 'R', 'L', 'A', 'B', 'M'};
constexpr std::size_t kHeaderSize = 40;

std::uint32_t fnv1a(const unsigned char* data, std::size_t n, std::uint32_t h = 2166136261u) {
  for (std::size_t k = 0; k < n; ++k) {
    h ^= data[k];
    h *= 16777619u;
  }
  return h;
}

template <class U>
void put(std::vector<unsigned char>& out, std::size_t at, U value) {
  std::memcpy(out.data() + at, &value, sizeof(U));
}
template <class U>
U get(const std::vector<unsigned char>& in, std::size_t at) {
  U value;
  std::memcpy(&value, in.data() + at, sizeof(U));
  return value;
}

void append(std::vector<float>& floats, const Eigen::Ref<const Eigen::MatrixXf>& m) {
  floats.insert(floats.end(), m.data(), m.data() + m.size());
}

}  // namespace

std::vector<unsigned char> serialize_model(const Model& model) {
  const int D = 3 * model.joints();
  nlohmann::json j;
  j["method"] = method_code(model.method);
  j["layout"] = model.layout;
  j["joints"] = model.joints();
  j["hyperparameters"] = nlohmann::json::parse(model.hyper.to_json());
  j["code_version"] = model.code_version;
  j["representation"] =
      model.norm.representation == Representation::Absolute ? "absolute" : "relative";
  j["excluded"] = model.norm.excluded;
  j["parameters"] = model.parameters.size();
  j["vogt_input_basis"] = {model.vogt.input_basis.rows(), model.vogt.input_basis.cols()};
  j["vogt_output_basis"] = {model.vogt.output_basis.rows(), model.vogt.output_basis.cols()};
  const std::string text = j.dump();
  std::vector<float> floats;
  for (const Eigen::VectorXf* v :
       {&model.norm.input_mean, &model.norm.input_std, &model.norm.output_mean,
        &model.norm.output_std, &model.norm.step_scale}) {
    if (v->size() != D) throw ModelFileError("model normalisation does not match its joints");
    append(floats, *v);
  }
  append(floats, model.parameters);
  append(floats, model.vogt.input_basis);
  append(floats, model.vogt.input_centre);
  append(floats, model.vogt.output_basis);
  append(floats, model.vogt.output_centre);
  std::vector<unsigned char> out(kHeaderSize + text.size() + floats.size() * sizeof(float));
  std::memcpy(out.data(), kMagic, 8);
  put<std::uint32_t>(out, 8, kModelFormatVersion);
  put<std::uint32_t>(out, 12, kHeaderSize);
  put<std::uint64_t>(out, 16, text.size());
  put<std::uint64_t>(out, 24, floats.size());
  std::memcpy(out.data() + kHeaderSize, text.data(), text.size());
  std::memcpy(out.data() + kHeaderSize + text.size(), floats.data(), floats.size() * sizeof(float));
  put<std::uint32_t>(out, 32, fnv1a(out.data() + kHeaderSize, out.size() - kHeaderSize));
  put<std::uint32_t>(out, 36, 0);
  return out;
}

Model deserialize_model(const std::vector<unsigned char>& in, const std::string& source) {
  auto fail = [&](const std::string& why) -> ModelFileError {
    return ModelFileError(source + ": " + why);
  };
  if (in.size() < kHeaderSize || std::memcmp(in.data(), kMagic, 8) != 0) {
    throw fail("not a PairLab model file");
  }
  const auto version = get<std::uint32_t>(in, 8);
  if (version != kModelFormatVersion) {
    throw fail("model format version " + std::to_string(version) + ", this PairLab reads version " +
               std::to_string(kModelFormatVersion));
  }
  const auto header = get<std::uint32_t>(in, 12);
  const auto json_size = get<std::uint64_t>(in, 16);
  const auto float_count = get<std::uint64_t>(in, 24);
  if (header != kHeaderSize || json_size > in.size() || float_count > in.size() ||
      in.size() != header + json_size + float_count * sizeof(float)) {
    throw fail("truncated or damaged (sizes in the header do not match the file's " +
               std::to_string(in.size()) + " bytes)");
  }
  if (get<std::uint32_t>(in, 32) != fnv1a(in.data() + header, in.size() - header)) {
    throw fail("damaged (checksum mismatch)");
  }
  Model m;
  std::vector<float> floats(float_count);
  std::memcpy(floats.data(), in.data() + header + json_size, float_count * sizeof(float));
  try {
    const auto j = nlohmann::json::parse(in.begin() + header, in.begin() + header + json_size);
    m.method = method_from_code(j.at("method").get<std::string>());
    m.layout = j.at("layout").get<std::string>();
    const Layout& layout = layout_by_name(m.layout);
    const int J = j.at("joints").get<int>();
    if (J != layout.joint_count()) throw fail("joint count does not match layout " + m.layout);
    m.hyper = HyperParameters::from_json(j.at("hyperparameters").dump());
    m.code_version = j.at("code_version").get<std::string>();
    m.norm.representation = j.at("representation").get<std::string>() == "absolute"
                                ? Representation::Absolute
                                : Representation::Relative;
    m.norm.excluded = j.at("excluded").get<std::vector<bool>>();
    const auto P = j.at("parameters").get<std::size_t>();
    const auto vin = j.at("vogt_input_basis").get<std::vector<Eigen::Index>>();
    const auto vout = j.at("vogt_output_basis").get<std::vector<Eigen::Index>>();
    const std::size_t D = 3 * static_cast<std::size_t>(J);
    const std::size_t expected =
        5 * D + P +
        static_cast<std::size_t>(vin[0] * vin[1] + vin[0] + vout[0] * vout[1] + vout[0]);
    if (m.norm.excluded.size() != static_cast<std::size_t>(J) || expected != float_count) {
      throw fail("inconsistent contents (sizes do not add up)");
    }
    const float* at = floats.data();
    auto take = [&](Eigen::Index rows, Eigen::Index cols) {
      Eigen::MatrixXf out = Eigen::Map<const Eigen::MatrixXf>(at, rows, cols);
      at += rows * cols;
      return out;
    };
    const auto d = static_cast<Eigen::Index>(D);
    m.norm.input_mean = take(d, 1);
    m.norm.input_std = take(d, 1);
    m.norm.output_mean = take(d, 1);
    m.norm.output_std = take(d, 1);
    m.norm.step_scale = take(d, 1);
    m.parameters = take(static_cast<Eigen::Index>(P), 1);
    m.vogt.input_basis = take(vin[0], vin[1]);
    m.vogt.input_centre = take(vin[0] > 0 ? vin[0] : 0, 1);
    m.vogt.output_basis = take(vout[0], vout[1]);
    m.vogt.output_centre = take(vout[0] > 0 ? vout[0] : 0, 1);
    if (m.method != Method::Vogt) {
      if (SequenceNet<float>(m.net_shape()).parameter_count() != m.parameters.size()) {
        throw fail("parameter count does not match the network described");
      }
    }
  } catch (const nlohmann::json::exception& e) {
    throw fail(std::string("unreadable description: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw fail(e.what());
  }
  return m;
}

void save_model_file(const Model& model, const std::filesystem::path& path) {
  const auto bytes = serialize_model(model);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw ModelFileError(path.string() + ": cannot write");
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw ModelFileError(path.string() + ": write failed");
}

Model load_model_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelFileError(path.string() + ": cannot open");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  return deserialize_model(bytes, path.string());
}

void require_layout(const Model& model, const std::string& layout, const std::string& what) {
  if (model.layout != layout) {
    throw ModelFileError("the model was trained on layout " + model.layout + ", " + what +
                         " uses layout " + layout);
  }
}

}  // namespace pairlab::trainer
