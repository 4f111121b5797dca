#include "trainer/model.h"

#include "schema/version.h"
#include "trainer/method_type.h"

namespace pairlab::trainer {

NetShape Model::net_shape() const {
  const int d = 3 * joints();
  return NetShape{d, d, hyper.hidden, hyper.layers, method_type(method).residual_path()};
}

std::string trainer_code_version() {
  return code_version() + ", model format 1";
}

Representation representation_of(Method method) {
  return method_type(method).representation();
}

LossSpec loss_spec(Method method, const HyperParameters& hyper) {
  return method_type(method).loss(hyper);
}

}  // namespace pairlab::trainer
