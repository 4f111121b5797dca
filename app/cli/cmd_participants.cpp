// pairlab participants list|add|edit|delete STUDY: the study's pseudonymous participants.
#include <iostream>
#include <memory>

#include "app/cli/cli_util.h"
#include "app/cli/command.h"
#include "dataset/names.h"

namespace pairlab::cli {
namespace {

struct ParticipantArgs {
  std::string study;
  std::string code;
  std::optional<double> height_m;
  std::optional<std::string> handedness;
  std::optional<std::string> consent_date;
  std::optional<std::string> note;
};

void add_fields(CLI::App* cmd, ParticipantArgs& args) {
  number_option(cmd, "--height", args.height_m, "Body height [m]", 1.0, 2.3);
  cmd->add_option("--handedness", args.handedness, "R, L or M (mixed)");
  cmd->add_option("--consent", args.consent_date, "Consent date, YYYY-MM-DD (empty: none)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            if (text.empty() || is_calendar_date(text)) return {};
            return "'" + text.substr(0, 40) + "' is not a calendar date YYYY-MM-DD";
          },
          "YYYY-MM-DD", "calendar_date"));
  cmd->add_option("--note", args.note, "Free text");
}

void apply_fields(const ParticipantArgs& args, Participant& p) {
  if (args.height_m) p.height_m = *args.height_m;
  if (args.handedness) {
    if (args.handedness->size() != 1) {
      throw UsageError("--handedness must be R, L or M, not '" + *args.handedness + "'");
    }
    p.handedness = handedness_from_code((*args.handedness)[0]);
  }
  if (args.consent_date) {
    p.consent_date = *args.consent_date;
  }
  if (args.note) p.note = *args.note;
}

void register_participants(CLI::App& root) {
  auto* cmd = root.add_subcommand("participants", "List, add, edit or delete participants");
  cmd->require_subcommand(1);
  auto args = std::make_shared<ParticipantArgs>();

  auto* list = cmd->add_subcommand("list", "List the participants");
  list->add_option("study", args->study, "Study file")->required();
  list->callback([args] {
    Study study = open_study(args->study, StudyAccess::ReadOnly);
    TextTable table({"code", "height_m", "handedness", "consent", "note"});
    for (const auto& p : study.participants()) {
      table.add({p.code, format_fixed(p.height_m, 2), std::string(1, handedness_code(p.handedness)),
                 p.consent_date, p.note});
    }
    table.print(std::cout);
  });

  auto* add = cmd->add_subcommand("add", "Add a participant");
  add->add_option("study", args->study, "Study file")->required();
  add->add_option("--code", args->code, "Pseudonymous code, e.g. P07")->required();
  add_fields(add, *args);
  add->callback([args] {
    Study study = open_study(args->study);
    Participant p;
    p.code = args->code;
    apply_fields(*args, p);
    study.add_participant(p);
    std::cout << "added participant " << p.code << "\n";
  });

  auto* edit = cmd->add_subcommand("edit", "Change a participant's fields");
  edit->add_option("study", args->study, "Study file")->required();
  edit->add_option("code", args->code, "Participant code")->required();
  add_fields(edit, *args);
  edit->callback([args] {
    Study study = open_study(args->study);
    auto p = study.find_participant(args->code);
    if (!p) throw UsageError("no participant '" + args->code + "' in " + args->study);
    apply_fields(*args, *p);
    study.update_participant(*p);
    std::cout << "updated participant " << p->code << "\n";
  });

  auto* remove = cmd->add_subcommand(
      "delete", "Delete a participant no take names, with their plan cells (none with takes)");
  remove->add_option("study", args->study, "Study file")->required();
  remove->add_option("code", args->code, "Participant code")->required();
  remove->callback([args] {
    Study study = open_study(args->study);
    auto p = study.find_participant(args->code);
    if (!p) throw UsageError("no participant '" + args->code + "' in " + args->study);
    const auto removed = study.delete_participant(p->id);
    const int pairings = removed.pairings;
    const int cells = removed.plan_cells;
    std::cout << "deleted participant " << p->code;
    if (pairings > 0) {
      std::cout << " with " << pairings << (pairings == 1 ? " pairing and " : " pairings and ")
                << cells << (cells == 1 ? " plan cell" : " plan cells") << " without takes";
    }
    std::cout << "\n";
  });
}

}  // namespace
PAIRLAB_COMMAND(register_participants);
}  // namespace pairlab::cli
