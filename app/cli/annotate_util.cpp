#include "app/cli/annotate_util.h"

#include "app/cli/command.h"

namespace pairlab::cli {

Take find_take_arg(const Study& study, const std::string& name) {
  if (auto take = study.find_take(name)) return *take;
  if (!name.empty() && name.find_first_not_of("0123456789") == std::string::npos) {
    try {
      return study.take(std::stoll(name));
    } catch (const std::exception&) {
    }
  }
  throw UsageError("no take '" + name + "' in " + study.path().string() +
                   " (give a take key or id)");
}

}  // namespace pairlab::cli
