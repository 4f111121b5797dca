// Cleaning operations on a take's frames. Cleaning is non-destructive: the study keeps the
// original frames and a recipe of CleaningStep rows; the cleaned take is the original with
// the active steps replayed in order (replay()). Frames keep their original Frame::index
// through every step, so annotations, which always use the original numbering, apply to the
// cleaned frames unchanged; only training_set() renumbers.
//
// Operations (CleaningStep::operation, parameters as JSON):
//   swap-persons  {}                                   A becomes B and B becomes A
//   trim          {"start": F, "end": G}               keep original frames F..G (inclusive)
//   fill-gaps     {"max_gap": N}                       interpolate untracked runs of <= N frames
//   smooth        {"filter": "savitzky-golay", "window": 7, "order": 2}
//                 {"filter": "one-euro", "min_cutoff": 1.0, "beta": 0.5, "d_cutoff": 1.0}
//   mirror        {"plane_x": 0.0}                     left/right mirror through x = plane_x
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "dataset/layout.h"
#include "dataset/pose.h"
#include "dataset/types.h"

namespace pairlab::annotate {

class CleaningError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr const char* kSwapPersons = "swap-persons";
inline constexpr const char* kTrim = "trim";
inline constexpr const char* kFillGaps = "fill-gaps";
inline constexpr const char* kSmooth = "smooth";
inline constexpr const char* kMirror = "mirror";

// Throws CleaningError when the take does not have two persons (one is absent in every frame).
std::vector<Frame> swap_persons(std::vector<Frame> frames);

// Keeps the frames whose index is in [start, end]; throws when the range is empty, reversed or
// reaches outside the frames given.
std::vector<Frame> trim(std::vector<Frame> frames, int start, int end);

// Each joint's runs of NotTracked frames of at most max_gap frames, with a known frame on
// both sides, become linear interpolations (marked Inferred: they were not measured); longer
// runs and runs at the take's ends stay NotTracked. Time comes from Frame::time_s.
std::vector<Frame> fill_gaps(const Layout& layout, std::vector<Frame> frames, int max_gap);

struct SmoothingParameters {
  std::string filter = "savitzky-golay";  // or "one-euro"
  int window = 7;                         // Savitzky-Golay: odd number of frames
  int order = 2;                          // Savitzky-Golay: polynomial order < window
  double min_cutoff_hz = 1.0;             // one-euro
  double beta = 0.5;                      // one-euro
  double d_cutoff_hz = 1.0;               // one-euro
  std::string to_json() const;
  // Throws CleaningError naming the field that is missing, of the wrong type or out of range.
  static SmoothingParameters from_json(const std::string& json);
};

// Smooths every known joint coordinate; untracked joints stay untracked and are not used.
// Savitzky-Golay runs over each joint's known frames (gaps are not bridged); one-euro restarts
// after every gap.
std::vector<Frame> smooth(const Layout& layout, std::vector<Frame> frames,
                          const SmoothingParameters& parameters);

// Mirrors both persons (pose.h mirrored()): a left hand becomes a right hand.
std::vector<Frame> mirror(const Layout& layout, std::vector<Frame> frames, float plane_x);

// One step: validates the operation and parameters and applies it.
std::vector<Frame> apply_step(const Layout& layout, std::vector<Frame> frames,
                              const CleaningStep& step);
// The steps in order (as Study::cleaning_steps gives them, inactive ones skipped).
std::vector<Frame> replay(const Layout& layout, std::vector<Frame> frames,
                          const std::vector<CleaningStep>& steps);

// An annotation (original numbering and persons) as it reads on the cleaned take: a person
// swap exchanges hand_a and hand_b, a mirror exchanges L and R. Frame numbers do not change.
Annotation cleaned_view(Annotation annotation, const std::vector<CleaningStep>& steps);
// True when the active steps leave A and B exchanged (an odd number of person swaps).
bool swaps_persons(const std::vector<CleaningStep>& steps);

// Builders for the steps' parameters, so callers never write JSON by hand.
CleaningStep swap_persons_step();
CleaningStep trim_step(int start, int end);
CleaningStep fill_gaps_step(int max_gap);
CleaningStep smooth_step(const SmoothingParameters& parameters);
CleaningStep mirror_step(float plane_x = 0.0f);

}  // namespace pairlab::annotate
