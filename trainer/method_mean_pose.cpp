// A floor for every table: B's mean pose over the training frames, wherever A is and whatever
// A does (the first frame is the start pose, as for every method). Its one parameter vector is
// that pose, fitted by the same optimiser as the other methods (the mean is the minimum of
// the squared error), so it trains, is stored, evaluated and reported like them. A method
// whose numbers are not clearly below it has learnt nothing from A.
#include "dataset/errors.h"
#include "trainer/method_type.h"
#include "trainer/model.h"
#include "trainer/objective.h"

namespace pairlab::trainer {
namespace {

// The squared error between the pose θ and every known entry of B in the clips asked.
class MeanPoseObjective : public Objective {
 public:
  MeanPoseObjective(double weight, const std::vector<EncodedClip>& clips)
      : weight_(weight), clips_(clips) {}

  double evaluate(const Eigen::VectorXf& pose, const std::vector<int>& which,
                  Eigen::VectorXf* grad) override {
    double sum = 0.0, count = 0.0;
    Eigen::VectorXd g = Eigen::VectorXd::Zero(pose.size());
    for (int c : which) {
      const EncodedClip& clip = clips_[c];
      const Eigen::MatrixXf diff =
          (clip.output.colwise() - pose).cwiseProduct(clip.output_mask) * -1.0f;
      sum += diff.cast<double>().squaredNorm();
      count += clip.output_mask.cast<double>().sum();
      g += diff.cast<double>().rowwise().sum();
    }
    count = std::max(1.0, count);
    if (grad) *grad = (g * (2.0 * weight_ / count)).cast<float>();
    return weight_ * sum / count;
  }

 private:
  double weight_;
  const std::vector<EncodedClip>& clips_;
};

class MeanPoseStep : public GeneratorStep {
 public:
  explicit MeanPoseStep(const Model& model) : pose_(model.parameters) {}
  void reset() override {}
  void step(const Eigen::VectorXf&, Eigen::VectorXf& prev, bool first) override {
    if (!first) prev = pose_;
  }

 private:
  Eigen::VectorXf pose_;
};

class MeanPose final : public AbsoluteBaseline {
 public:
  std::string code() const override { return "mean-pose"; }
  std::string title() const override { return "floor: B's mean pose (ignores A)"; }
  std::optional<PaperRow> paper_row() const override { return std::nullopt; }
  void prepare(Model&, const std::vector<EncodedClip>&) const override {}
  // The normalised features' origin is the training mean already: training starts there.
  void initialise(Model& model, std::mt19937&) const override {
    model.parameters = Eigen::VectorXf::Zero(3 * model.joints());
  }
  std::unique_ptr<Objective> objective(const Model& model, const std::vector<EncodedClip>& clips,
                                       ThreadPool&) const override {
    return std::make_unique<MeanPoseObjective>(model.hyper.w_rel, clips);
  }
  std::unique_ptr<GeneratorStep> generator_step(const Model& model) const override {
    if (model.parameters.size() != 3 * model.joints()) {
      throw InternalError("mean-pose model parameters do not match its joints");
    }
    return std::make_unique<MeanPoseStep>(model);
  }
  // No section: the pose is its parameters.
  SectionSize model_section_size(const Model& model, const nlohmann::json&,
                                 std::uint64_t) const override {
    return {3 * model.joints(), 0};
  }
  std::string size_text(const HyperParameters&) const override { return "one pose"; }
};

}  // namespace

std::vector<const MethodType*> mean_pose_method_types() {
  static const MeanPose mean_pose;
  return {&mean_pose};
}

}  // namespace pairlab::trainer
