#include "app/cli/hyper_flags.h"

#include <algorithm>

#include "app/cli/cli_util.h"

namespace pairlab::cli {

HyperFlags::HyperFlags(CLI::App* cmd, const std::set<std::string>& left_out) {
  using trainer::FieldKind;
  for (const trainer::HyperField& field : trainer::hyper_schema()) {
    if (left_out.count(field.name)) continue;
    auto flag = std::make_unique<Flag>();
    flag->field = &field;
    // The alias first: CLI11 names an option by its first name in messages, and users and
    // scripts know --lr.
    const std::string names = (field.alias.empty() ? "" : "--" + field.alias + ",") + field.flag();
    const std::string help = (field.shared() ? "" : "(" + field.owner + ") ") + field.help;
    switch (field.kind) {
      case FieldKind::Whole:
      case FieldKind::Seed:
        flag->option =
            number_option(cmd, names, flag->whole, help, static_cast<std::int64_t>(field.low),
                          static_cast<std::uint64_t>(field.high));
        break;
      case FieldKind::Real:
        // An open upper end is checked by check_hyperparameters, which names it.
        flag->option =
            number_option(cmd, names, flag->real, help, field.low, field.high, field.low_open);
        break;
      case FieldKind::Flag:
        flag->option = cmd->add_option(names, flag->on_off, help + ": on | off")
                           ->check(CLI::IsMember({"on", "off"}));
        break;
    }
    flags_.push_back(std::move(flag));
  }
}

void HyperFlags::apply(trainer::HyperParameters& h, const std::string& method) const {
  for (const auto& flag : flags_) {
    if (flag->option->count() == 0) continue;
    const trainer::HyperField& field = *flag->field;
    if (!field.shared() && field.owner != method) continue;
    switch (field.kind) {
      case trainer::FieldKind::Whole:
      case trainer::FieldKind::Seed:
        field.set(h, static_cast<double>(flag->whole));
        break;
      case trainer::FieldKind::Real:
        field.set(h, flag->real);
        break;
      case trainer::FieldKind::Flag:
        field.set(h, flag->on_off == "on" ? 1.0 : 0.0);
        break;
    }
    h.given.insert(field.name);  // meant at any size of study (for_training_set)
  }
}

void HyperFlags::refuse_unused(const std::vector<std::string>& methods) const {
  for (const auto& flag : flags_) {
    const trainer::HyperField& field = *flag->field;
    if (flag->option->count() == 0 || field.shared()) continue;
    if (std::find(methods.begin(), methods.end(), field.owner) == methods.end()) {
      std::string list;
      for (const auto& m : methods) list += (list.empty() ? "" : ", ") + m;
      // The command line is wrong (exit 2), as for a value out of its range.
      throw CLI::ValidationError(
          field.flag(), "is " + field.owner + "'s own hyper-parameter, not used by " + list);
    }
  }
}

bool HyperFlags::given(const std::string& name) const {
  for (const auto& flag : flags_) {
    if (flag->field->name == name) return flag->option->count() > 0;
  }
  return false;
}

}  // namespace pairlab::cli
