#include "app/cli/annotate_util.h"

#include <cctype>

#include "app/cli/command.h"
#include "dataset/number_text.h"

namespace pairlab::cli {

Take find_take_arg(const Study& study, const std::string& name) {
  if (auto take = study.find_take(name)) return *take;
  // An id by PairLab's number rule: "010", "5abc" and "1e30" are no take ids (stoll read them
  // as 10, 5 and 1).
  std::string why;
  if (const auto id = read_whole_number(name, &why); id && *id > 0) {
    try {
      return study.take(*id);
    } catch (const StudyError&) {
    }
  }
  const bool looks_numeric = !name.empty() && (std::isdigit(static_cast<unsigned char>(name[0])) ||
                                               name[0] == '-' || name[0] == '+');
  throw UsageError("no take " + shown_number_text(name) + " in " + study.path().string() +
                   " (give a take key or id" +
                   (looks_numeric && !why.empty() ? "; as an id it " + why : "") + ")");
}

}  // namespace pairlab::cli
