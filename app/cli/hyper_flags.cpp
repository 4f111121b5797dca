#include "app/cli/hyper_flags.h"

#include <string>
#include <vector>

#include "app/cli/cli_util.h"
#include "app/cli/flag_refusal.h"
#include "trainer/method_type.h"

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
    if (flag->option->count() > 0) refuse_unread(flag->field->flag(), *flag->field, methods);
  }
}

bool HyperFlags::given(const std::string& name) const {
  for (const auto& flag : flags_) {
    if (flag->field->name == name) return flag->option->count() > 0;
  }
  return false;
}

namespace {

// "a", "a or b", "a, b or c"
std::string listed(const std::vector<std::string>& codes, const std::string& last) {
  std::string out;
  for (std::size_t k = 0; k < codes.size(); ++k) {
    out += (k == 0 ? "" : k + 1 == codes.size() ? last : ", ") + codes[k];
  }
  return out;
}

}  // namespace

trainer::Method method_of_flag(const std::string& code, const std::string& flag) {
  try {
    return trainer::method_from_code(code);
  } catch (const std::exception& e) {
    refuse_flag(flag, e);
  }
}

void refuse_unread(const std::string& where, const trainer::HyperField& field,
                   const std::vector<std::string>& methods) {
  for (const std::string& code : methods) {
    if (trainer::method_from_code(code).type().reads(field)) return;
  }
  std::vector<std::string> readers;
  for (const trainer::Method method : trainer::all_methods()) {
    if (method.type().reads(field)) readers.push_back(trainer::method_code(method));
  }
  const std::string who = readers.empty()       ? "no method uses it"
                          : readers.size() == 1 ? "only " + readers[0] + " uses it"
                                                : "only " + listed(readers, " and ") + " use it";
  // The command line is wrong (exit 2), as for a value out of its range.
  throw CLI::ValidationError(where, "not used by " + listed(methods, " or ") + "; " + who);
}

}  // namespace pairlab::cli
