// pairlab annotate suggest|set|agreement|history|adjudicate: annotating takes from the terminal.
#include <cmath>
#include <iostream>
#include <memory>
#include <sstream>

#include "annotate/agreement.h"
#include "annotate/records.h"
#include "annotate/suggest.h"
#include "annotate/suggest_study.h"
#include "app/cli/annotate_util.h"
#include "app/cli/cli_util.h"
#include "app/cli/command.h"

namespace pairlab::cli {
namespace {

using namespace pairlab::annotate;

std::string optional_text(const std::optional<int>& v) {
  return v ? std::to_string(*v) : "-";
}
std::string hands_text(const Annotation& a) {
  std::string s;
  s += a.hand_a ? hand_code(*a.hand_a) : '-';
  s += a.hand_b ? hand_code(*a.hand_b) : '-';
  return s;
}
std::string status_text(const std::optional<bool>& accepted) {
  return accepted ? (*accepted ? "accepted" : "rejected") : "-";
}

void register_suggest(CLI::App& parent) {
  struct Args {
    std::string study;
    std::vector<std::string> takes;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = parent.add_subcommand(
      "suggest",
      "Compute the contact frame and hands of every complete take (annotator 'suggested')");
  cmd->add_option("study", args->study, "Study file")->required();
  cmd->add_option("--take", args->takes, "Only these takes (key or id; repeatable)");
  cmd->callback([args] {
    Study study = open_study(args->study);
    std::vector<Take> takes;
    if (args->takes.empty()) {
      takes = takes_to_suggest(study);
    } else {
      for (const auto& t : args->takes) takes.push_back(find_take_arg(study, t));
    }
    const SuggestReport report = suggest_and_save(study, takes);
    TextTable table({"take", "contact", "hands", "confidence", "saved"});
    for (const SuggestedTake& done : report.takes) {
      const Annotation& a = done.annotation;
      table.add({done.take.key, optional_text(a.contact_frame), hands_text(a),
                 format_fixed(a.confidence, 2), done.saved ? "new version" : "unchanged"});
    }
    table.print(std::cout);
    const int saved = report.saved;
    std::cout << takes.size() << " takes, " << saved << " new suggestions\n";
  });
}

void register_set(CLI::App& parent) {
  struct Args {
    std::string study;
    std::string take;
    std::string annotator;
    std::optional<int> contact;
    std::optional<std::string> hands;
    std::optional<std::string> trim;
    std::vector<std::string> flags;
    bool clear_flags = false;
    bool accept = false;
    bool reject = false;
    bool undecided = false;
    std::optional<std::string> note;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = parent.add_subcommand(
      "set", "Save a new version of one take's annotation (fields not given keep their value)");
  cmd->add_option("study", args->study, "Study file")->required();
  cmd->add_option("take", args->take, "Take key or id")->required();
  cmd->add_option("--annotator", args->annotator, "Your name")->required();
  number_option(cmd, "--contact", args->contact, "Contact frame (0-based, the take's numbering)", 0,
                10000000);
  cmd->add_option("--hands", args->hands, "Hands of A and B: two of L R B, e.g. RL or BB");
  cmd->add_option("--trim", args->trim, "First and last frame kept, START:END");
  cmd->add_option("--flag", args->flags,
                  "Quality flag: glitch, occlusion, swapped, incomplete, other (repeatable or "
                  "comma-separated)");
  cmd->add_flag("--clear-flags", args->clear_flags, "Remove the flags of the previous version");
  auto* accept = cmd->add_flag("--accept", args->accept, "Accept the take for training");
  auto* reject = cmd->add_flag("--reject", args->reject, "Reject the take");
  auto* undecided = cmd->add_flag("--undecided", args->undecided, "Clear accept/reject");
  accept->excludes(reject)->excludes(undecided);
  reject->excludes(undecided);
  cmd->add_option("--note", args->note, "Free text (with --flag other: what is wrong)");
  cmd->callback([args] {
    Study study = open_study(args->study);
    const Take take = find_take_arg(study, args->take);
    Annotation a;
    // Read and write under one write lock, so a concurrent edit by the same annotator (studio
    // and terminal) is never merged into a stale base.
    study.transaction([&] {
      if (auto previous = study.current_annotation(take.id, args->annotator)) a = *previous;
      a.take_id = take.id;
      a.annotator = args->annotator;
      a.adjudicated = false;
      a.confidence = 1.0;
      if (args->contact) a.contact_frame = *args->contact;
      if (args->hands) std::tie(a.hand_a, a.hand_b) = parse_hands(*args->hands);
      if (args->trim) std::tie(a.trim_start, a.trim_end) = parse_trim(*args->trim);
      if (args->clear_flags) a.flags = 0;
      for (const auto& f : args->flags) a.flags |= parse_flags(f);
      if (args->accept) a.accepted = true;
      if (args->reject) a.accepted = false;
      if (args->undecided) a.accepted.reset();
      if (args->note) a.note = *args->note;
      save_annotation(study, a);
    });
    const auto saved = study.current_annotation(take.id, args->annotator);
    std::cout << "saved take " << take.key << " by " << args->annotator << ", version "
              << (saved ? saved->version : 0) << ": contact " << optional_text(a.contact_frame)
              << ", hands " << hands_text(a) << ", trim " << optional_text(a.trim_start) << ":"
              << optional_text(a.trim_end) << ", " << status_text(a.accepted) << "\n";
  });
}

void register_agreement(CLI::App& parent) {
  struct Args {
    std::string study;
    std::string annotators;
    int tolerance = 2;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = parent.add_subcommand("agreement", "Compare two annotators over the study's takes");
  cmd->add_option("study", args->study, "Study file")->required();
  cmd->add_option("--annotators", args->annotators, "Two names, comma-separated: a,b")->required();
  number_option(cmd, "--tolerance", args->tolerance, "Contact frames this close agree", 0, 100000);
  cmd->callback([args] {
    const auto comma = args->annotators.find(',');
    if (comma == std::string::npos || comma == 0 || comma + 1 == args->annotators.size() ||
        args->annotators.find(',', comma + 1) != std::string::npos) {
      throw UsageError("--annotators needs two names separated by a comma, not '" +
                       args->annotators + "'");
    }
    const std::string first = args->annotators.substr(0, comma);
    const std::string second = args->annotators.substr(comma + 1);
    Study study = open_study(args->study, StudyAccess::ReadOnly);
    for (const auto& name : {first, second}) {
      const auto known = study.annotators();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        throw UsageError("no annotations by '" + name + "' in " + args->study);
      }
    }
    AgreementOptions options;
    options.tolerance_frames = args->tolerance;
    const Agreement a = agreement(study, {}, first, second, options);
    auto number = [](double v, int d) { return std::isfinite(v) ? format_fixed(v, d) : "n/a"; };
    std::cout << "takes annotated by both: " << a.takes << "\n"
              << "contact frame: mean absolute difference " << number(a.contact_mean_abs_diff, 2)
              << " frames, within +-" << args->tolerance << " frames "
              << number(100.0 * a.contact_within_tolerance, 1) << "% (" << a.contact_pairs
              << " takes)\n"
              << "hands: Cohen's kappa A " << number(a.kappa_hand_a, 3) << " (" << a.hand_pairs_a
              << "), B " << number(a.kappa_hand_b, 3) << " (" << a.hand_pairs_b << "), together "
              << number(a.kappa_hands, 3) << "\n"
              << a.disagreements.size() << " takes to adjudicate\n";
    if (!a.disagreements.empty()) {
      TextTable table({"take", first + " contact", second + " contact", first + " hands",
                       second + " hands", "why"});
      for (const auto& d : a.disagreements) {
        table.add({d.take_key, optional_text(d.contact_first), optional_text(d.contact_second),
                   d.hands_first, d.hands_second, d.reason});
      }
      table.print(std::cout);
    }
  });
}

void register_history(CLI::App& parent) {
  struct Args {
    std::string study;
    std::string take;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = parent.add_subcommand("history", "Every version of a take's annotations");
  cmd->add_option("study", args->study, "Study file")->required();
  cmd->add_option("take", args->take, "Take key or id")->required();
  cmd->callback([args] {
    Study study = open_study(args->study, StudyAccess::ReadOnly);
    const Take take = find_take_arg(study, args->take);
    const auto history = annotation_history_view(study, take.id);
    if (history.empty()) {
      std::cout << "take " << take.key << " has no annotations\n";
      return;
    }
    std::cout << history_text(history);
  });
}

void register_adjudicate(CLI::App& parent) {
  struct Args {
    std::string study;
    std::string take;
    std::string from;
    std::string by;
    bool accept = false;
    bool reject = false;
    std::optional<int> contact;
    std::optional<std::string> hands;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = parent.add_subcommand(
      "adjudicate",
      "Choose the version training uses: an annotator's current one, optionally amended");
  cmd->add_option("study", args->study, "Study file")->required();
  cmd->add_option("take", args->take, "Take key or id")->required();
  cmd->add_option("--from", args->from, "Annotator whose current version is chosen")->required();
  cmd->add_option("--by", args->by, "Your name (the adjudicator)")->required();
  number_option(cmd, "--contact", args->contact, "Amend the contact frame", 0, 10000000);
  cmd->add_option("--hands", args->hands, "Amend the hands, e.g. RL");
  auto* accept = cmd->add_flag("--accept", args->accept, "Accept the take");
  cmd->add_flag("--reject", args->reject, "Reject the take")->excludes(accept);
  cmd->callback([args] {
    Study study = open_study(args->study);
    const Take take = find_take_arg(study, args->take);
    auto chosen = study.current_annotation(take.id, args->from);
    if (!chosen) {
      throw UsageError("take " + take.key + " has no annotation by '" + args->from + "'");
    }
    if (args->contact) chosen->contact_frame = *args->contact;
    if (args->hands) std::tie(chosen->hand_a, chosen->hand_b) = parse_hands(*args->hands);
    if (args->accept) chosen->accepted = true;
    if (args->reject) chosen->accepted = false;
    adjudicate(study, *chosen, args->by);
    std::cout << "adjudicated take " << take.key << " by " << args->by << " from " << args->from
              << ": contact " << optional_text(chosen->contact_frame) << ", hands "
              << hands_text(*chosen) << ", " << status_text(chosen->accepted) << "\n";
  });
}

void register_annotate(CLI::App& root) {
  auto* cmd = root.add_subcommand("annotate", "Suggest, set, compare and adjudicate annotations");
  cmd->require_subcommand(1);
  register_suggest(*cmd);
  register_set(*cmd);
  register_agreement(*cmd);
  register_history(*cmd);
  register_adjudicate(*cmd);
}

}  // namespace
PAIRLAB_COMMAND(register_annotate);
}  // namespace pairlab::cli
