#include "trainer/method_type.h"

namespace pairlab::trainer {

bool relative_only(const std::string& shared_field) {
  return shared_field == "w_bone" || shared_field == "keep_bones" ||
         shared_field == "symmetric_bones" || shared_field == "w_contact" ||
         shared_field == "w_contact_near" || shared_field == "contact_temperature_m";
}

bool AbsoluteBaseline::uses(const std::string& shared_field) const {
  return shared_field != "hidden" && shared_field != "layers" && shared_field != "w_rel" &&
         shared_field != "w_abs" && !relative_only(shared_field);
}

LossSpec AbsoluteBaseline::loss(const HyperParameters& hyper) const {
  LossSpec spec;
  spec.representation = Representation::Absolute;
  spec.w_rep = hyper.w_rel;
  spec.w_abs = 0.0;
  return spec;
}

}  // namespace pairlab::trainer
