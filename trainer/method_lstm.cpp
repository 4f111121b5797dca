// The four LSTM methods of table 1: one recurrent network (sequence_net.h), differing in the
// representation it generates, the loss terms and the residual path.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "dataset/errors.h"
#include "trainer/half_weights.h"
#include "trainer/kernels.h"
#include "trainer/method_type.h"
#include "trainer/model.h"
#include "trainer/objective.h"

namespace pairlab::trainer {
namespace {

// One step of the recurrent network on the live path: packed weights (pack_for_gemv) so a
// step is one stream through memory; with half weights (trainer/half_weights.h) the LSTM
// matrices are half as many bytes (the head, 75 x 256, is small and stays float).
class LstmStep : public GeneratorStep {
 public:
  explicit LstmStep(const Model& model)
      : model_(model),
        dims_(3 * model.joints()),
        gemv_half_(generator_weights() == WeightPrecision::Fp16 ? gemv_half() : nullptr) {
    const NetShape shape = model.net_shape();
    SequenceNet<float> net(shape);
    if (model.parameters.size() != net.parameter_count()) {
      throw InternalError("model parameters do not match its shape");
    }
    residual_ = shape.residual;
    auto view = net.view(model.parameters.data());
    layers_ = view.layers;
    packed_head_ = pack_for_gemv(shape.output, shape.hidden, view.head_weight.data(), shape.output);
    head_b_ = Eigen::VectorXf(view.head_bias);
    out_.setZero(shape.output);
    for (const auto& layer : layers_) {
      if (gemv_half_) {
        half_layers_.push_back(pack_for_gemv_half(4 * layer.hidden, layer.input + layer.hidden,
                                                  layer.weight.data(), 4 * layer.hidden));
      } else {
        packed_layers_.push_back(pack_for_gemv(4 * layer.hidden, layer.input + layer.hidden,
                                               layer.weight.data(), 4 * layer.hidden));
      }
      xh_.push_back(Eigen::VectorXf::Zero(layer.input + layer.hidden));
      gates_.push_back(Eigen::VectorXf::Zero(4 * layer.hidden));
      c_.push_back(Eigen::VectorXf::Zero(layer.hidden));
      tc_.push_back(Eigen::VectorXf::Zero(layer.hidden));
    }
  }

  void reset() override {
    for (auto& v : xh_) v.setZero();
    for (auto& v : c_) v.setZero();
  }

  void step(const Eigen::VectorXf& held, Eigen::VectorXf& prev, bool first) override {
    if (first) return;  // the first frame's output is the start pose itself
    const Kernels<float>& k = kernels<float>();
    const int L = static_cast<int>(layers_.size());
    for (int l = 0; l < L; ++l) {
      const auto& p = layers_[l];
      const int H = p.hidden;
      auto& xh = xh_[l];
      if (l == 0) {
        xh.head(dims_) = held;
        xh.segment(dims_, dims_) = prev;
      } else {
        xh.head(p.input) = xh_[l - 1].tail(layers_[l - 1].hidden);
      }
      const int K = p.input + H;
      if (gemv_half_) {
        gemv_half_(4 * H, K, half_layers_[l].data(), xh.data(), gates_[l].data(), odd_step_);
      } else {
        k.gemv(4 * H, K, packed_layers_[l].data(), xh.data(), gates_[l].data(), odd_step_);
      }
      // c is updated in place (c_{t-1} is zero after reset); h_t goes where the next step
      // reads h_{t-1}.
      k.lstm_forward(H, 1, gates_[l].data(), 4 * H, p.bias.data(), c_[l].data(), c_[l].data(),
                     tc_[l].data(), H, xh.data() + p.input, H);
    }
    const int H = layers_[L - 1].hidden;
    k.gemv(static_cast<int>(out_.size()), H, packed_head_.data(),
           xh_[L - 1].data() + layers_[L - 1].input, out_.data(), odd_step_);
    odd_step_ = !odd_step_;
    out_ += head_b_;
    if (residual_) {
      prev += out_.cwiseProduct(model_.norm.step_scale);
    } else {
      prev = out_;
    }
  }

 private:
  const Model& model_;
  int dims_ = 0;
  bool residual_ = true;
  GemvHalf gemv_half_ = nullptr;  // set: the LSTM weights are half (half_layers_)
  bool odd_step_ = false;         // alternates the GEMVs' row order (trainer/kernels.h)
  std::vector<LstmParams<float>> layers_;
  std::vector<std::vector<float>> packed_layers_;
  std::vector<std::vector<std::uint16_t>> half_layers_;
  std::vector<float> packed_head_;
  Eigen::VectorXf head_b_, out_;
  std::vector<Eigen::VectorXf> xh_, gates_, c_, tc_;
};

class LstmMethod : public MethodType {
 public:
  bool residual_path() const override { return true; }
  bool uses(const std::string& field) const override {
    // The single-representation LSTMs have one loss term (w_rel weighs their own one).
    if (field == "w_abs") return both_terms();
    if (relative_only(field)) {
      return representation() == Representation::Relative;
    }
    return true;
  }
  LossSpec loss(const HyperParameters& hyper) const override {
    LossSpec spec;
    spec.representation = representation();
    spec.w_rep = hyper.w_rel;
    spec.w_abs = both_terms() ? hyper.w_abs : 0.0;
    spec.w_bone = representation() == Representation::Relative ? hyper.w_bone : 0.0;
    spec.w_contact = representation() == Representation::Relative ? hyper.w_contact : 0.0;
    spec.w_contact_near = representation() == Representation::Relative ? hyper.w_contact_near : 0.0;
    spec.contact_temperature_m = hyper.contact_temperature_m;
    return spec;
  }
  void prepare(Model&, const std::vector<EncodedClip>&) const override {}
  void initialise(Model& model, std::mt19937& rng) const override {
    SequenceNet<float> net(model.net_shape());
    model.parameters.resize(net.parameter_count());
    auto view = net.view(model.parameters.data());
    const float a = 1.0f / std::sqrt(static_cast<float>(model.hyper.hidden));
    std::uniform_real_distribution<float> u(-a, a);
    for (Eigen::Index k = 0; k < model.parameters.size(); ++k) model.parameters[k] = u(rng);
    // A forget bias of 1 lets the cell keep its state early in training.
    for (auto& layer : view.layers) layer.bias.segment(layer.hidden, layer.hidden).array() += 1.0f;
    // A quiet head: the first residual steps barely move the start pose.
    view.head_weight *= 0.1f;
    view.head_bias.setZero();
  }
  std::unique_ptr<Objective> objective(const Model& model, const std::vector<EncodedClip>& clips,
                                       ThreadPool& pool) const override {
    return make_lstm_objective(model, clips, pool);
  }
  std::unique_ptr<GeneratorStep> generator_step(const Model& model) const override {
    return std::make_unique<LstmStep>(model);
  }
  // No section: the network is all there is (files before the section was the method's carry
  // Vogt's entries as [0, 0], with no numbers; they are not read).
  SectionSize model_section_size(const Model& model, const nlohmann::json&,
                                 std::uint64_t) const override {
    return {SequenceNet<float>(model.net_shape()).parameter_count(), 0};
  }
  std::string size_text(const HyperParameters& h) const override {
    return "hidden " + std::to_string(h.hidden) + " · " + std::to_string(h.layers) +
           (h.layers == 1 ? " layer" : " layers");
  }
  std::string loss_weights_text(const HyperParameters& h) const override {
    std::ostringstream out;
    out << std::setprecision(3);
    if (h.w_rel != 1.0 || h.w_abs != 1.0) out << " · weights " << h.w_rel << "/" << h.w_abs;
    if (h.w_bone != 0.0) out << " · bone weight " << h.w_bone;
    if (h.w_contact != 0.0) {
      out << " · contact-timing weight " << h.w_contact;
      if (h.contact_temperature_m != HyperParameters{}.contact_temperature_m)
        out << " at " << h.contact_temperature_m * 100.0 << " cm";
    }
    if (h.w_contact_near != 0.0) out << " · near-contact weight " << h.w_contact_near;
    return out.str();
  }

 protected:
  // The absolute term of the proposed loss besides the representation's own.
  virtual bool both_terms() const = 0;
};

class Proposed final : public LstmMethod {
 public:
  std::string code() const override { return "proposed"; }
  std::string title() const override { return "proposed (residual LSTM + both losses)"; }
  std::optional<PaperRow> paper_row() const override { return PaperRow{3.64, 3.10, 3.69, 13.4}; }
  Representation representation() const override { return Representation::Relative; }
  bool proposed() const override { return true; }

 private:
  bool both_terms() const override { return true; }
};

class LstmAbsolute final : public LstmMethod {
 public:
  std::string code() const override { return "lstm-abs"; }
  std::string title() const override { return "LSTM + absolute representation"; }
  std::optional<PaperRow> paper_row() const override { return PaperRow{3.96, 3.58, 4.45, 17.6}; }
  Representation representation() const override { return Representation::Absolute; }

 private:
  bool both_terms() const override { return false; }
};

class LstmRelative final : public LstmMethod {
 public:
  std::string code() const override { return "lstm-rel"; }
  std::string title() const override { return "LSTM + relative representation"; }
  std::optional<PaperRow> paper_row() const override { return PaperRow{3.92, 3.32, 4.39, 16.3}; }
  Representation representation() const override { return Representation::Relative; }

 private:
  bool both_terms() const override { return false; }
};

class NoResidual final : public LstmMethod {
 public:
  std::string code() const override { return "no-residual"; }
  std::string title() const override { return "proposed loss, no residual path"; }
  std::optional<PaperRow> paper_row() const override { return std::nullopt; }
  Representation representation() const override { return Representation::Relative; }
  bool residual_path() const override { return false; }

 private:
  bool both_terms() const override { return true; }
};

}  // namespace

std::vector<const MethodType*> lstm_method_types() {
  static const LstmAbsolute absolute;
  static const LstmRelative relative;
  static const Proposed proposed;
  static const NoResidual no_residual;
  return {&absolute, &relative, &proposed, &no_residual};
}

}  // namespace pairlab::trainer
