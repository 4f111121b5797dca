#include "trainer/kept_bones.h"

#include <utility>
#include <vector>

#include "dataset/layout.h"
#include "trainer/model.h"

namespace pairlab::trainer {
namespace {

template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;

// Below this length (metres) a bone has no direction worth keeping.
template <class T>
constexpr T shortest_bone() {
  return T(1e-6);
}

}  // namespace

template <class T>
KeptBones<T>::KeptBones(Tree tree, Vec<T> mean, Vec<T> stdev, std::vector<int> mirror)
    : tree_(std::move(tree)),
      mean_(std::move(mean)),
      stdev_(std::move(stdev)),
      mirror_(std::move(mirror)) {}

template <class T>
void KeptBones<T>::lengths_of(const T* start, T* lengths) const {
  for (int j = 0; j < tree_.joints(); ++j) {
    if (tree_.parent[j] < 0) {
      lengths[j] = T(0);
      continue;
    }
    const V3<T> v =
        mean_.template segment<3>(3 * j) +
        stdev_.template segment<3>(3 * j).cwiseProduct(Eigen::Map<const V3<T>>(start + 3 * j));
    lengths[j] = v.norm();
  }
  if (mirror_.empty()) return;
  const std::vector<T> own(lengths, lengths + tree_.joints());
  for (int j = 0; j < tree_.joints(); ++j) {
    const int m = mirror_[j];
    // A bone whose mirror has no length (an excluded joint) keeps its own.
    if (m != j && own[j] > shortest_bone<T>() && own[m] > shortest_bone<T>())
      lengths[j] = (own[j] + own[m]) / T(2);
  }
}

template <class T>
void KeptBones<T>::apply(const T* lengths, T* frame) const {
  for (int j = 0; j < tree_.joints(); ++j) {
    if (tree_.parent[j] < 0) continue;
    Eigen::Map<V3<T>> y(frame + 3 * j);
    const auto mu = mean_.template segment<3>(3 * j);
    const auto sigma = stdev_.template segment<3>(3 * j);
    const V3<T> v = mu + sigma.cwiseProduct(y);
    const T length = v.norm();
    if (length <= shortest_bone<T>()) continue;
    y = ((lengths[j] / length) * v - mu).cwiseQuotient(sigma);
  }
}

template <class T>
void KeptBones<T>::backward(const T* lengths, const T* before, T* g) const {
  for (int j = 0; j < tree_.joints(); ++j) {
    if (tree_.parent[j] < 0) continue;
    const auto mu = mean_.template segment<3>(3 * j);
    const auto sigma = stdev_.template segment<3>(3 * j);
    const V3<T> v = mu + sigma.cwiseProduct(Eigen::Map<const V3<T>>(before + 3 * j));
    const T length = v.norm();
    if (length <= shortest_bone<T>()) continue;
    Eigen::Map<V3<T>> gj(g + 3 * j);
    const V3<T> u = v / length;
    const V3<T> w = gj.cwiseQuotient(sigma);  // dL/dv'
    gj = ((lengths[j] / length) * (w - u * u.dot(w))).cwiseProduct(sigma);
  }
}

std::unique_ptr<KeptBones<float>> kept_bones_of(const Model& model) {
  if (!model.hyper.keep_bones || model.norm.representation != Representation::Relative) {
    return nullptr;
  }
  const Layout& layout = layout_by_name(model.layout);
  return std::make_unique<KeptBones<float>>(
      tree_of(layout), model.norm.output_mean, model.norm.output_std,
      model.hyper.symmetric_bones ? layout.mirror : std::vector<int>{});
}

template class KeptBones<float>;
template class KeptBones<double>;

}  // namespace pairlab::trainer
