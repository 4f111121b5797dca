#include "trainer/model.h"

#include "schema/version.h"

namespace pairlab::trainer {

NetShape Model::net_shape() const {
  const int d = 3 * joints();
  return NetShape{d, d, hyper.hidden, hyper.layers, method != Method::NoResidual};
}

std::string trainer_code_version() {
  return code_version() + ", model format 1";
}

Representation representation_of(Method method) {
  return method == Method::LstmAbsolute || method == Method::Vogt ? Representation::Absolute
                                                                  : Representation::Relative;
}

LossSpec loss_spec(Method method, const HyperParameters& hyper) {
  LossSpec spec;
  spec.representation = representation_of(method);
  spec.w_rep = hyper.w_rel;
  spec.w_abs = (method == Method::Proposed || method == Method::NoResidual) ? hyper.w_abs : 0.0;
  return spec;
}

}  // namespace pairlab::trainer
