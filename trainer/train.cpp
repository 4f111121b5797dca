#include "trainer/train.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>

#include "trainer/objective.h"
#include "trainer/optimizer.h"

namespace pairlab::trainer {
namespace {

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

void initialise(Model& model, std::mt19937& rng) {
  if (model.method == Method::Vogt) {
    Mlp<float> mlp{static_cast<int>(model.vogt.input_basis.cols()), model.hyper.vogt_hidden,
                   static_cast<int>(model.vogt.output_basis.cols())};
    model.parameters.resize(mlp.parameter_count());
    std::uniform_real_distribution<float> u1(-1.0f, 1.0f);
    const float a1 = 1.0f / std::sqrt(static_cast<float>(mlp.input));
    const float a2 = 1.0f / std::sqrt(static_cast<float>(mlp.hidden));
    const std::ptrdiff_t first = std::ptrdiff_t{mlp.hidden} * mlp.input + mlp.hidden;
    for (Eigen::Index k = 0; k < model.parameters.size(); ++k) {
      model.parameters[k] = u1(rng) * (k < first ? a1 : a2);
    }
    return;
  }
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

void prepare_vogt(Model& model, const std::vector<EncodedClip>& train) {
  Eigen::Index cols = 0;
  for (const auto& c : train) cols += c.frames();
  // Every third frame is plenty for the covariance and keeps it cheap.
  const int stride = 3;
  std::vector<Eigen::MatrixXf> windows;
  const int D = static_cast<int>(train[0].input.rows());
  Eigen::MatrixXf in(static_cast<Eigen::Index>(model.hyper.vogt_window) * D,
                     (cols + stride - 1) / stride + static_cast<Eigen::Index>(train.size()));
  Eigen::MatrixXf out(D, in.cols());
  Eigen::Index at = 0;
  for (const auto& c : train) {
    const Eigen::MatrixXf w = vogt_windows(c, model.hyper.vogt_window);
    for (int f = 0; f < c.frames(); f += stride) {
      in.col(at) = w.col(f);
      out.col(at) = c.output.col(f);
      ++at;
    }
  }
  pca(in.leftCols(at), model.hyper.vogt_pca_input, model.vogt.input_basis, model.vogt.input_centre);
  pca(out.leftCols(at), model.hyper.vogt_pca_output, model.vogt.output_basis,
      model.vogt.output_centre);
}

double mean_loss(Objective& objective, const Eigen::VectorXf& params, int count, int batch) {
  if (count == 0) return 0.0;
  double total = 0.0;
  for (int start = 0; start < count; start += batch) {
    std::vector<int> which;
    for (int k = start; k < std::min(count, start + batch); ++k) which.push_back(k);
    total += objective.evaluate(params, which, nullptr) * static_cast<double>(which.size());
  }
  return total / count;
}

}  // namespace

TrainResult train_model(Method method, const std::string& layout_name,
                        const std::vector<Clip>& clips, const HyperParameters& hyper,
                        const ProgressCallback& progress, const std::atomic<bool>* cancel) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  check_hyperparameters(hyper);
  const Layout& layout = layout_by_name(layout_name);
  if (clips.empty()) throw std::invalid_argument("no training clips");
  std::mt19937 rng(hyper.seed);
  std::vector<int> order(clips.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  int n_val =
      static_cast<int>(std::lround(hyper.validation_fraction * static_cast<double>(clips.size())));
  if (hyper.validation_fraction > 0.0 && clips.size() >= 2) n_val = std::max(1, n_val);
  n_val = std::min<int>(n_val, static_cast<int>(clips.size()) - 1);
  std::vector<Clip> train_clips, val_clips;
  for (std::size_t k = 0; k < order.size(); ++k) {
    (static_cast<int>(k) < n_val ? val_clips : train_clips).push_back(clips[order[k]]);
  }

  TrainResult result;
  result.training_clips = static_cast<int>(train_clips.size());
  result.validation_clips = static_cast<int>(val_clips.size());
  Model& model = result.model;
  model.method = method;
  model.layout = layout.name;
  model.hyper = hyper;
  model.code_version = trainer_code_version();
  model.norm = compute_normalisation(layout, representation_of(method), train_clips);
  std::vector<EncodedClip> train_enc, val_enc;
  for (const Clip& c : train_clips) train_enc.push_back(encode_clip(layout, model.norm, c));
  for (const Clip& c : val_clips) val_enc.push_back(encode_clip(layout, model.norm, c));
  if (method == Method::Vogt) prepare_vogt(model, train_enc);
  initialise(model, rng);

  ThreadPool pool(hyper.threads);
  auto train_objective = make_objective(model, train_enc, pool);
  auto val_objective = make_objective(model, val_enc, pool);
  Adam adam(model.parameters.size(), AdamSettings{hyper.learning_rate});
  Eigen::VectorXf params = model.parameters, grad, best = params;
  double best_val = std::numeric_limits<double>::infinity();
  std::vector<int> shuffled(train_enc.size());
  std::iota(shuffled.begin(), shuffled.end(), 0);
  for (int epoch = 1; epoch <= hyper.epochs; ++epoch) {
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    double train_sum = 0.0;
    int train_n = 0;
    for (std::size_t start = 0; start < shuffled.size(); start += hyper.batch) {
      if (cancel && cancel->load()) break;
      std::vector<int> which(shuffled.begin() + start,
                             shuffled.begin() + std::min(shuffled.size(), start + hyper.batch));
      const double loss = train_objective->evaluate(params, which, &grad);
      if (!std::isfinite(loss)) {
        throw std::runtime_error("training diverged (loss is not finite) at epoch " +
                                 std::to_string(epoch) + "; try a lower learning rate");
      }
      clip_global_norm(grad, hyper.clip_norm);
      adam.step(params, grad);
      train_sum += loss * static_cast<double>(which.size());
      train_n += static_cast<int>(which.size());
    }
    if (cancel && cancel->load()) {
      result.cancelled = true;
      if (train_n == 0) break;
    }
    EpochReport report;
    report.epoch = epoch;
    report.epochs = hyper.epochs;
    report.train_loss = train_n ? train_sum / train_n : 0.0;
    report.validation_loss =
        val_enc.empty()
            ? report.train_loss
            : mean_loss(*val_objective, params, static_cast<int>(val_enc.size()), hyper.batch);
    if (report.validation_loss < best_val) {
      best_val = report.validation_loss;
      best = params;
      result.best_epoch = epoch;
    }
    report.best_validation_loss = best_val;
    report.best_epoch = result.best_epoch;
    report.elapsed_s = std::chrono::duration<double>(Clock::now() - t0).count();
    report.eta_s = report.elapsed_s / epoch * (hyper.epochs - epoch);
    result.history.push_back(report);
    if (progress) progress(report);
    if (result.cancelled) break;
    if (epoch - result.best_epoch >= hyper.patience) {
      result.stopped_early = true;
      break;
    }
  }
  model.parameters = best;
  result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

double evaluate_loss(const Model& model, const std::vector<Clip>& clips) {
  const Layout& layout = layout_by_name(model.layout);
  std::vector<EncodedClip> enc;
  for (const Clip& c : clips) enc.push_back(encode_clip(layout, model.norm, c));
  ThreadPool pool(model.hyper.threads);
  auto objective = make_objective(model, enc, pool);
  return mean_loss(*objective, model.parameters, static_cast<int>(enc.size()), model.hyper.batch);
}

}  // namespace pairlab::trainer
