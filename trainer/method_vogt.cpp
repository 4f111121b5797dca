// The conventional method (Vogt et al.): the input person's last frames -> PCA -> a tanh MLP
// -> PCA coefficients of the partner's pose, frame by frame (mlp.h).
//
// Its own hyper-parameters (vogt_window, vogt_pca_input, vogt_pca_output, vogt_hidden: flat keys
// of the stored JSON, as before they were its own) and its model-file section (the two PCA
// bases and their centres, after the parameters) are declared here and nowhere else.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <nlohmann/json.hpp>

#include "dataset/errors.h"
#include "trainer/method_schema.h"
#include "trainer/method_type.h"
#include "trainer/mlp.h"
#include "trainer/model.h"
#include "trainer/model_file.h"
#include "trainer/objective.h"

namespace pairlab::trainer {
namespace {

// Its hyper-parameters, read once from the schema's values.
struct VogtHyper {
  int window, pca_input, pca_output, hidden;
};
VogtHyper vogt_hyper(const HyperParameters& h) {
  auto whole = [&](const char* name) { return static_cast<int>(hyper_value(h, name)); };
  return {whole("vogt_window"), whole("vogt_pca_input"), whole("vogt_pca_output"),
          whole("vogt_hidden")};
}

// The model's section, by the names it is kept under (Model::section).
struct VogtBases {
  const Eigen::MatrixXf& input_basis;  // [window·3J x k_in], components as columns
  const Eigen::MatrixXf& input_centre;
  const Eigen::MatrixXf& output_basis;  // [3J x k_out]
  const Eigen::MatrixXf& output_centre;
};
VogtBases bases_of(const Model& m) {
  return {m.section.at("input_basis"), m.section.at("input_centre"), m.section.at("output_basis"),
          m.section.at("output_centre")};
}

Mlp<float> mlp_of(const Model& model) {
  const VogtBases v = bases_of(model);
  return Mlp<float>{static_cast<int>(v.input_basis.cols()), vogt_hyper(model.hyper).hidden,
                    static_cast<int>(v.output_basis.cols())};
}

// Principal directions of the columns of `data` (top k, as columns) and their centre.
void pca(const Eigen::MatrixXf& data, int k, Eigen::MatrixXf& basis, Eigen::VectorXf& centre) {
  centre = data.rowwise().mean();
  const Eigen::MatrixXf centred = data.colwise() - centre;
  const Eigen::MatrixXd cov =
      (centred * centred.transpose()).cast<double>() / std::max<double>(1.0, data.cols() - 1.0);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(cov);
  k = std::min<int>(k, static_cast<int>(data.rows()));
  // Eigenvalues come in increasing order: the last k columns, largest first.
  basis = solver.eigenvectors().rightCols(k).rowwise().reverse().cast<float>();
}

class VogtObjective : public Objective {
 public:
  VogtObjective(const Model& model, const std::vector<EncodedClip>& clips)
      : bases_(bases_of(model)), w_rel_(model.hyper.w_rel), mlp_(mlp_of(model)) {
    const int window = vogt_hyper(model.hyper).window;
    for (const EncodedClip& c : clips) {
      coefficients_.push_back(bases_.input_basis.transpose() *
                              (vogt_windows(c, window).colwise() - bases_.input_centre.col(0)));
      target_.push_back(c.output);
      mask_.push_back(c.output_mask);
    }
  }

  double evaluate(const Eigen::VectorXf& params, const std::vector<int>& which,
                  Eigen::VectorXf* grad) override {
    int n = 0;
    for (int c : which) n += static_cast<int>(coefficients_[c].cols());
    Eigen::MatrixXf p(mlp_.input, n), y(target_[0].rows(), n), m(y.rows(), n);
    int at = 0;
    for (int c : which) {
      const int F = static_cast<int>(coefficients_[c].cols());
      p.middleCols(at, F) = coefficients_[c];
      y.middleCols(at, F) = target_[c];
      m.middleCols(at, F) = mask_[c];
      at += F;
    }
    Eigen::MatrixXf z, o;
    mlp_.forward(params.data(), p, z, o);
    Eigen::MatrixXf pose = bases_.output_basis * o;
    pose.colwise() += bases_.output_centre.col(0);
    const Eigen::MatrixXf diff = (pose - y).cwiseProduct(m);
    const double count = std::max(1.0, static_cast<double>(m.sum()));
    const double loss = w_rel_ * diff.squaredNorm() / count;
    if (grad) {
      grad->setZero(params.size());
      const Eigen::MatrixXf d_o =
          bases_.output_basis.transpose() * diff * static_cast<float>(2.0 * w_rel_ / count);
      mlp_.backward(params.data(), p, z, d_o, grad->data());
    }
    return loss;
  }

 private:
  VogtBases bases_;
  double w_rel_;
  Mlp<float> mlp_;
  std::vector<Eigen::MatrixXf> coefficients_, target_, mask_;
};

class VogtStep : public GeneratorStep {
 public:
  explicit VogtStep(const Model& model)
      : model_(model),
        bases_(bases_of(model)),
        mlp_(mlp_of(model)),
        dims_(3 * model.joints()),
        window_frames_(vogt_hyper(model.hyper).window) {
    if (model.parameters.size() != mlp_.parameter_count()) {
      throw InternalError("model parameters do not match its shape");
    }
    window_.setZero(static_cast<Eigen::Index>(window_frames_) * dims_);
    centred_.setZero(window_.size());
    coeff_.setZero(mlp_.input);
    hidden_.setZero(mlp_.hidden);
    out_.setZero(mlp_.output);
  }

  void reset() override { window_.setZero(); }

  void step(const Eigen::VectorXf& held, Eigen::VectorXf& prev, bool first) override {
    const int w = window_frames_;
    if (first) {
      for (int k = 0; k < w; ++k)
        window_.segment(static_cast<Eigen::Index>(k) * dims_, dims_) = held;
    } else {
      // Shift the window by one frame (cheap next to the products below).
      for (int k = 0; k + 1 < w; ++k) {
        window_.segment(static_cast<Eigen::Index>(k) * dims_, dims_) =
            window_.segment(static_cast<Eigen::Index>(k + 1) * dims_, dims_);
      }
      window_.tail(dims_) = held;
    }
    const VogtBases& v = bases_;
    centred_ = window_ - v.input_centre.col(0);
    coeff_.noalias() = v.input_basis.transpose() * centred_;
    const auto p = mlp_.view(model_.parameters.data());
    hidden_.noalias() = p.w1 * coeff_;
    hidden_ = (hidden_ + p.b1).array().tanh();
    out_.noalias() = p.w2 * hidden_;
    out_ += p.b2;
    prev = v.output_centre.col(0);
    prev.noalias() += v.output_basis * out_;
  }

 private:
  const Model& model_;
  VogtBases bases_;
  Mlp<float> mlp_;
  int dims_ = 0;
  int window_frames_ = 1;
  Eigen::VectorXf window_, centred_, coeff_, hidden_, out_;
};

class Vogt final : public AbsoluteBaseline {
 public:
  std::string code() const override { return "vogt"; }
  std::string title() const override { return "conventional (Vogt et al.)"; }
  std::optional<PaperRow> paper_row() const override { return PaperRow{8.18, 4.91, 12.74, 54.4}; }
  // The paper's comparison: the proposed method against this one.
  bool compared_by_default() const override { return true; }

  // Its network is its own: vogt_hidden, not the LSTM's hidden (which it does not read).
  std::vector<HyperField> own_hyperparameters() const override {
    return {
        whole_field("vogt_window", 1, 1000, 10, "Window (frames)",
                    "frames of the input person the conventional method sees"),
        whole_field("vogt_pca_input", 1, 4096, 30, "PCA input",
                    "PCA components of the input window"),
        whole_field("vogt_pca_output", 1, 4096, 15, "PCA output",
                    "PCA components of the generated pose"),
        whole_field("vogt_hidden", 1, 4096, 128, "Hidden (MLP)",
                    "hidden units of the conventional method's MLP"),
    };
  }

  void prepare(Model& model, const std::vector<EncodedClip>& train) const override {
    const VogtHyper hyper = vogt_hyper(model.hyper);
    Eigen::Index cols = 0;
    for (const auto& c : train) cols += c.frames();
    // Every third frame is plenty for the covariance and keeps it cheap.
    const int stride = 3;
    const int D = static_cast<int>(train[0].input.rows());
    Eigen::MatrixXf in(static_cast<Eigen::Index>(hyper.window) * D,
                       (cols + stride - 1) / stride + static_cast<Eigen::Index>(train.size()));
    Eigen::MatrixXf out(D, in.cols());
    Eigen::Index at = 0;
    for (const auto& c : train) {
      const Eigen::MatrixXf w = vogt_windows(c, hyper.window);
      for (int f = 0; f < c.frames(); f += stride) {
        in.col(at) = w.col(f);
        out.col(at) = c.output.col(f);
        ++at;
      }
    }
    Eigen::MatrixXf input_basis, output_basis;
    Eigen::VectorXf input_centre, output_centre;
    pca(in.leftCols(at), hyper.pca_input, input_basis, input_centre);
    pca(out.leftCols(at), hyper.pca_output, output_basis, output_centre);
    model.section = {{"input_basis", input_basis},
                     {"input_centre", input_centre},
                     {"output_basis", output_basis},
                     {"output_centre", output_centre}};
  }

  void initialise(Model& model, std::mt19937& rng) const override {
    const Mlp<float> mlp = mlp_of(model);
    model.parameters.resize(mlp.parameter_count());
    std::uniform_real_distribution<float> u1(-1.0f, 1.0f);
    const float a1 = 1.0f / std::sqrt(static_cast<float>(mlp.input));
    const float a2 = 1.0f / std::sqrt(static_cast<float>(mlp.hidden));
    const std::ptrdiff_t first = std::ptrdiff_t{mlp.hidden} * mlp.input + mlp.hidden;
    for (Eigen::Index k = 0; k < model.parameters.size(); ++k) {
      model.parameters[k] = u1(rng) * (k < first ? a1 : a2);
    }
  }

  std::unique_ptr<Objective> objective(const Model& model, const std::vector<EncodedClip>& clips,
                                       ThreadPool&) const override {
    return std::make_unique<VogtObjective>(model, clips);
  }

  std::unique_ptr<GeneratorStep> generator_step(const Model& model) const override {
    return std::make_unique<VogtStep>(model);
  }

  // The section as format 1 has always held it: the bases' shapes in the description
  // ("vogt_input_basis": [rows, columns]), then each basis and its centre after the parameters.
  void write_model_section(const Model& m, nlohmann::json& description,
                           std::vector<float>& numbers) const override {
    const VogtBases v = bases_of(m);
    description["vogt_input_basis"] = {v.input_basis.rows(), v.input_basis.cols()};
    description["vogt_output_basis"] = {v.output_basis.rows(), v.output_basis.cols()};
    for (const Eigen::MatrixXf* part :
         {&v.input_basis, &v.input_centre, &v.output_basis, &v.output_centre}) {
      numbers.insert(numbers.end(), part->data(), part->data() + part->size());
    }
  }

  SectionSize model_section_size(const Model& m, const nlohmann::json& description,
                                 std::uint64_t most) const override {
    const VogtHyper h = vogt_hyper(m.hyper);
    const auto [in_rows, in_cols] = section_shape(description, "vogt_input_basis", most);
    const auto [out_rows, out_cols] = section_shape(description, "vogt_output_basis", most);
    const auto D = static_cast<Eigen::Index>(3 * m.joints());
    const Eigen::Index window_rows = Eigen::Index{h.window} * D;
    if (in_rows != window_rows || in_cols < 1 ||
        in_cols > std::min<Eigen::Index>(h.pca_input, window_rows)) {
      throw RefusedInput("vogt_input_basis [" + std::to_string(in_rows) + ", " +
                         std::to_string(in_cols) + "] does not match vogt_window " +
                         std::to_string(h.window) + " and vogt_pca_input " +
                         std::to_string(h.pca_input));
    }
    if (out_rows != D || out_cols < 1 || out_cols > std::min<Eigen::Index>(h.pca_output, D)) {
      throw RefusedInput("vogt_output_basis [" + std::to_string(out_rows) + ", " +
                         std::to_string(out_cols) + "] does not match layout " + m.layout +
                         " and vogt_pca_output " + std::to_string(h.pca_output));
    }
    SectionSize size;
    size.parameters = Mlp<float>{static_cast<int>(in_cols), h.hidden, static_cast<int>(out_cols)}
                          .parameter_count();
    size.numbers =
        static_cast<std::uint64_t>(in_rows * in_cols + in_rows + out_rows * out_cols + out_rows);
    return size;
  }

  void read_model_section(Model& m, const nlohmann::json& description,
                          const float* numbers) const override {
    const auto [in_rows, in_cols] = section_shape(description, "vogt_input_basis", ~0ull);
    const auto [out_rows, out_cols] = section_shape(description, "vogt_output_basis", ~0ull);
    auto take = [&](Eigen::Index rows, Eigen::Index cols) {
      Eigen::MatrixXf out = Eigen::Map<const Eigen::MatrixXf>(numbers, rows, cols);
      numbers += rows * cols;
      return out;
    };
    m.section.clear();
    m.section["input_basis"] = take(in_rows, in_cols);
    m.section["input_centre"] = take(in_rows, 1);
    m.section["output_basis"] = take(out_rows, out_cols);
    m.section["output_centre"] = take(out_rows, 1);
  }

  void adjust_defaults(HyperParameters& h) const override {
    // Held-back participants stop the MLP after 1-5 epochs on the demo (RMSE 8.7-10.1 cm
    // against 7.7 with random validation clips): it keeps random clips.
    h.validate_by_participant = false;
    // Augmentation never helped its hand error at any size measured (it fits its PCA bases to
    // the recorded clips).
    h.augment = false;
  }

  std::string size_text(const HyperParameters& hyper) const override {
    const VogtHyper h = vogt_hyper(hyper);
    return "window " + std::to_string(h.window) + " · PCA " + std::to_string(h.pca_input) + "/" +
           std::to_string(h.pca_output) + " · hidden " + std::to_string(h.hidden);
  }
};

}  // namespace

std::vector<const MethodType*> vogt_method_types() {
  static const Vogt vogt;
  return {&vogt};
}

}  // namespace pairlab::trainer
