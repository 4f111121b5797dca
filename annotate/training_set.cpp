#include "annotate/training_set.h"

#include <algorithm>
#include <map>
#include <set>

#include "annotate/recipe.h"

namespace pairlab::annotate {
namespace {

bool is_person(const std::string& annotator) {
  return annotator != kSimulatorAnnotator && annotator != kSuggestionAnnotator;
}

std::vector<std::string> persons_of(const Study& study, Id take_id) {
  std::vector<std::string> out;
  for (const Annotation& a : study.annotation_history(take_id)) {
    if (is_person(a.annotator) && std::find(out.begin(), out.end(), a.annotator) == out.end())
      out.push_back(a.annotator);
  }
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The label decision for one take: an annotation, or why there is none.
struct Choice {
  std::optional<Annotation> annotation;
  LeftOut why = LeftOut::NotComplete;
  std::string reason;
};

Choice left(LeftOut why, std::string reason) {
  return Choice{std::nullopt, why, std::move(reason)};
}

Choice chosen(const Annotation& a) {
  return Choice{a, LeftOut::NotComplete, {}};
}

// A person's version counts only once that person accepted it.
Choice decided(const Annotation& a, const std::string& who) {
  if (a.accepted == false) return left(LeftOut::Rejected, "rejected by " + who);
  if (a.accepted != true) return left(LeftOut::NotAccepted, "not accepted yet by " + who);
  return chosen(a);
}

// Suggestions and the simulator carry no decision; a person's rejection of the take still
// keeps it out (it says the recording is unfit, whoever labels it).
Choice undecided_labels(const Study& study, Id take_id, const std::string& annotator,
                        LeftOut missing, const std::string& missing_reason) {
  auto a = study.current_annotation(take_id, annotator);
  if (!a) return left(missing, missing_reason);
  std::optional<Annotation> person = study.adjudicated_annotation(take_id);
  if (!person) {
    const auto persons = persons_of(study, take_id);
    if (persons.size() == 1) person = study.current_annotation(take_id, persons.front());
  }
  if (person && person->accepted == false)
    return left(LeftOut::Rejected, "rejected by " + person->annotator);
  if (a->accepted == false) return left(LeftOut::Rejected, "rejected by " + annotator);
  return chosen(*a);
}

Choice choose(const Study& study, const Take& take, const LabelPolicy& labels) {
  if (take.status != TakeStatus::Complete) return left(LeftOut::NotComplete, "not complete");
  // A live take's B is a model's output too: training on it would learn the model back.
  if (take.source == TakeSource::Generated || take.has_generated_partner()) {
    return left(LeftOut::Generated, "generated");
  }
  switch (labels.source) {
    case LabelSource::AdjudicatedOrSole: {
      if (auto adjudicated = study.adjudicated_annotation(take.id))
        return decided(*adjudicated, adjudicated->annotator + " (adjudicated)");
      const auto persons = persons_of(study, take.id);
      if (persons.empty()) return left(LeftOut::NoPersonAnnotation, "no annotation by a person");
      if (persons.size() > 1) {
        return left(LeftOut::SeveralAnnotators,
                    "annotated by " + joined(persons) + " and not adjudicated");
      }
      return decided(*study.current_annotation(take.id, persons.front()), persons.front());
    }
    case LabelSource::Adjudicated: {
      const auto adjudicated = study.adjudicated_annotation(take.id);
      if (!adjudicated) return left(LeftOut::NotAdjudicated, "no adjudicated annotation");
      return decided(*adjudicated, adjudicated->annotator + " (adjudicated)");
    }
    case LabelSource::Annotator: {
      const auto a = study.current_annotation(take.id, labels.annotator);
      if (!a) return left(LeftOut::NoAnnotationByAnnotator, "no annotation by " + labels.annotator);
      return decided(*a, labels.annotator);
    }
    case LabelSource::Suggested:
      return undecided_labels(study, take.id, kSuggestionAnnotator, LeftOut::NoSuggestion,
                              "no stored suggestion");
    case LabelSource::Simulator:
      return undecided_labels(study, take.id, kSimulatorAnnotator, LeftOut::NoSimulatorTruth,
                              "no simulator ground truth");
  }
  return left(LeftOut::NotComplete, "unknown label policy");
}

// Hands the annotation leaves open come from the recorded condition (original persons).
Choice with_hands(Choice choice, const Take& take) {
  if (!choice.annotation) return choice;
  Annotation& a = *choice.annotation;
  if (!a.hand_a && take.hands) a.hand_a = take.hands->a;
  if (!a.hand_b && take.hands) a.hand_b = take.hands->b;
  if (!a.hand_a || !a.hand_b) return left(LeftOut::HandsUnknown, "hands unknown");
  return choice;
}

// The take as the cleaned frames read: the recorded condition and the participants follow
// person swaps and mirrors like the annotation does.
Take cleaned_take(const Study& study, Take take) {
  const auto steps = study.cleaning_steps(take.id);
  if (take.hands) {
    Annotation condition;
    condition.hand_a = take.hands->a;
    condition.hand_b = take.hands->b;
    condition = cleaned_view(condition, steps);
    take.hands = HandCombination{*condition.hand_a, *condition.hand_b};
  }
  if (swaps_persons(steps)) std::swap(take.participant_a, take.participant_b);
  return take;
}

std::string phrase(const SkippedTake& s, const LabelPolicy& labels) {
  switch (s.why) {
    case LeftOut::NotComplete:
      return "not complete";
    case LeftOut::Generated:
      return "generated";
    case LeftOut::NoPersonAnnotation:
      return "without an annotation by a person";
    case LeftOut::SeveralAnnotators:
      return "annotated by several people and not adjudicated";
    case LeftOut::NotAdjudicated:
      return "not adjudicated";
    case LeftOut::NoAnnotationByAnnotator:
      return "without an annotation by " + labels.annotator;
    case LeftOut::NoSuggestion:
      return "without a stored suggestion";
    case LeftOut::NoSimulatorTruth:
      return "without the simulator's ground truth";
    case LeftOut::NotAccepted:
      return "not accepted yet";
    case LeftOut::Rejected:
      return "rejected";
    case LeftOut::HandsUnknown:
      return "with hands unknown";
    case LeftOut::TooFewFrames:
      return "with fewer than 2 frames after cleaning and trimming";
    case LeftOut::ContactOutside:
      return "with the contact frame outside the cleaned frames";
  }
  return "?";
}

}  // namespace

LabelCensus label_census(const Study& study, const std::vector<Id>& take_ids,
                         const LabelPolicy& labels) {
  LabelCensus out;
  out.labels = labels;
  for (Id id : take_ids) {
    const Take take = study.take(id);
    const Choice c = with_hands(choose(study, take, labels), take);
    if (c.annotation) {
      ++out.labelled;
    } else {
      out.skipped.push_back({id, take.key, c.why, c.reason});
    }
  }
  return out;
}

TrainingSet training_set(const Study& study, const std::vector<Id>& take_ids,
                         const LabelPolicy& labels, const TakeProgress& each) {
  TrainingSet out;
  out.labels = labels;
  const int total = static_cast<int>(take_ids.size());
  int done = -1;
  for (Id id : take_ids) {
    if (++done > 0 && each && !each(done, total)) return out;
    const Take take = study.take(id);
    auto skip = [&](LeftOut why, const std::string& reason) {
      out.skipped.push_back({id, take.key, why, reason});
    };
    const Choice choice = with_hands(choose(study, take, labels), take);
    if (!choice.annotation) {
      skip(choice.why, choice.reason);
      continue;
    }
    std::vector<Frame> frames = cleaned_frames(study, id);
    Annotation view = cleaned_annotation(study, *choice.annotation);
    const int start = view.trim_start.value_or(frames.empty() ? 0 : frames.front().index);
    const int end = view.trim_end.value_or(frames.empty() ? -1 : frames.back().index);
    std::erase_if(frames, [&](const Frame& f) { return f.index < start || f.index > end; });
    if (frames.size() < 2) {
      skip(LeftOut::TooFewFrames,
           std::to_string(frames.size()) + " frames left after cleaning and trimming (2 needed)");
      continue;
    }
    if (view.contact_frame &&
        (*view.contact_frame < frames.front().index || *view.contact_frame > frames.back().index)) {
      skip(LeftOut::ContactOutside, "contact frame " + std::to_string(*view.contact_frame) +
                                        " is outside the cleaned frames " +
                                        std::to_string(frames.front().index) + ".." +
                                        std::to_string(frames.back().index));
      continue;
    }
    const int first = frames.front().index;
    const double t0 = frames.front().time_s;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      frames[k].index = static_cast<int>(k);
      frames[k].time_s -= t0;
    }
    // Cleaning never drops frames inside the kept range, so the contact moves by the offset.
    if (view.contact_frame) *view.contact_frame -= first;
    view.trim_start = 0;
    view.trim_end = static_cast<int>(frames.size()) - 1;
    LabelledTake labelled{cleaned_take(study, take), std::move(frames), std::move(view)};
    labelled.take.frame_count = static_cast<int>(labelled.frames.size());
    out.takes.push_back(std::move(labelled));
  }
  if (each) each(total, total);
  return out;
}

std::string left_out_summary(const std::vector<SkippedTake>& skipped, const LabelPolicy& labels) {
  std::map<LeftOut, std::pair<int, std::string>> counts;
  for (const auto& s : skipped) {
    auto& [n, text] = counts[s.why];
    ++n;
    text = phrase(s, labels);
  }
  std::vector<std::pair<int, std::string>> ordered;
  for (const auto& [why, entry] : counts) ordered.push_back(entry);
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  std::string out;
  for (const auto& [n, text] : ordered)
    out += (out.empty() ? "" : ", ") + std::to_string(n) + " " + text;
  return out;
}

std::string left_out_remedy(const std::vector<SkippedTake>& skipped, const LabelPolicy& labels,
                            const std::string& study) {
  std::set<LeftOut> seen;
  for (const auto& s : skipped) seen.insert(s.why);
  const std::string set = "pairlab annotate set " + study + " TAKE --annotator NAME";
  const std::string suggest = "pairlab annotate suggest " + study + " then --labels suggested";
  std::vector<std::string> fixes;
  auto add = [&](const std::string& fix) {
    if (std::find(fixes.begin(), fixes.end(), fix) == fixes.end()) fixes.push_back(fix);
  };
  for (LeftOut why : seen) {
    switch (why) {
      case LeftOut::NoPersonAnnotation:
      case LeftOut::NoAnnotationByAnnotator:
        add("annotate them (" + set + " --contact F --hands RL --accept), or use suggestions (" +
            suggest + ")");
        break;
      case LeftOut::NotAdjudicated:
      case LeftOut::SeveralAnnotators:
        add("adjudicate them (pairlab annotate adjudicate " + study +
            " TAKE --from NAME --by NAME --accept), or train with --labels annotator:NAME" +
            (labels.source == LabelSource::Adjudicated ? " or --labels adjudicated-or-sole" : ""));
        break;
      case LeftOut::NotAccepted:
        add("accept them (" + set + " --accept)");
        break;
      case LeftOut::NoSuggestion:
        add("store suggestions (pairlab annotate suggest " + study + ")");
        break;
      case LeftOut::NoSimulatorTruth:
        add("only simulated takes have the simulator's ground truth: annotate them (" + set +
            " --contact F --hands RL --accept) or use suggestions (" + suggest + ")");
        break;
      case LeftOut::HandsUnknown:
        add("give the hands (" + set + " --hands RL)");
        break;
      case LeftOut::TooFewFrames:
      case LeftOut::ContactOutside:
        add("check the trims (pairlab clean " + study + " TAKE list; " + set +
            " --trim A:B --contact F)");
        break;
      case LeftOut::NotComplete:
      case LeftOut::Generated:
      case LeftOut::Rejected:
        break;
    }
  }
  std::string out;
  for (const auto& f : fixes) out += (out.empty() ? "" : "; ") + f;
  return out;
}

}  // namespace pairlab::annotate
