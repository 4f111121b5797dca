// The training set: the one place that decides which takes a run learns from and what they
// look like. The trainer (trainer/study_runs.h), `pairlab train` and the Train page all go
// through it.
//
// For each take asked for:
//   - complete and not generated, or it is left out;
//   - the annotation is the one the label policy names (label_policy.h); a take without one,
//     not accepted, or rejected by a person is left out with the reason;
//   - hands the annotation leaves open come from the take's recorded condition;
//   - the frames are the cleaned frames (the recipe replayed: person swaps, the recipe's trim,
//     gap filling, smoothing, mirror), cut to the annotation's trim and renumbered from 0 with
//     time from 0; the annotation is moved to the same numbering and read through the recipe
//     (person swaps exchange A and B, mirrors exchange L and R), and so is the take's
//     recorded condition (LabelledTake::take.hands, participants).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "annotate/label_policy.h"
#include "dataset/study.h"

namespace pairlab::annotate {

struct LabelledTake {
  Take take;                  // hands and participants as cleaned; frame_count of `frames`
  std::vector<Frame> frames;  // cleaned, trimmed, renumbered from 0
  Annotation annotation;      // in the numbering and persons of `frames`; hands filled
};

// Why a take is left out; counted by left_out_summary().
enum class LeftOut {
  NotComplete,
  Generated,
  NoPersonAnnotation,  // adjudicated-or-sole: nobody but suggestions/simulator annotated it
  SeveralAnnotators,   // adjudicated-or-sole: several persons, none adjudicated
  NotAdjudicated,      // adjudicated
  NoAnnotationByAnnotator,
  NoSuggestion,
  NoSimulatorTruth,
  NotAccepted,  // the version is undecided
  Rejected,
  HandsUnknown,
  TooFewFrames,  // fewer than 2 after cleaning and trimming
  ContactOutside,
};

struct SkippedTake {
  Id take_id = 0;
  std::string take_key;
  LeftOut why = LeftOut::NotComplete;
  std::string reason;  // one line for this take, e.g. "no annotation by a person"
};

struct TrainingSet {
  LabelPolicy labels;
  std::vector<LabelledTake> takes;
  std::vector<SkippedTake> skipped;  // in the order asked
};

// Called after each take is read, with how many of how many are done; returning false stops
// the reading there (the set holds the takes read so far). A study of thousands of takes
// takes seconds to read: the Train page shows it and can be cancelled meanwhile.
using TakeProgress = std::function<bool(int done, int total)>;

TrainingSet training_set(const Study& study, const std::vector<Id>& take_ids,
                         const LabelPolicy& labels = {}, const TakeProgress& each = {});

// The labels part alone (no frames read, no cleaning replayed): what the Train page counts
// before Start. `skipped` holds the takes the label policy leaves out; the frames can leave
// out more (TooFewFrames, ContactOutside) once training_set() reads them.
struct LabelCensus {
  LabelPolicy labels;
  int labelled = 0;
  std::vector<SkippedTake> skipped;
};
LabelCensus label_census(const Study& study, const std::vector<Id>& take_ids,
                         const LabelPolicy& labels = {});

// "6 without an annotation by a person, 3 rejected" (largest count first); "" for none.
std::string left_out_summary(const std::vector<SkippedTake>& skipped, const LabelPolicy& labels);
// The commands that give the left-out takes labels, for `study` (a path or name); "" when
// nothing can (rejected, generated, incomplete takes).
std::string left_out_remedy(const std::vector<SkippedTake>& skipped, const LabelPolicy& labels,
                            const std::string& study);

}  // namespace pairlab::annotate
