// The study's vocabulary as plain C++ types: participants, pairings, conditions, plan cells,
// takes, annotations, splits, training runs and metrics. The store (study.h) reads and writes
// them; nothing here knows SQL. Ids are the study file's row ids (0 = not yet stored).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace pairlab {

using Id = long long;

// Now as the study stores times: ISO 8601 UTC with milliseconds, "2026-12-13T03:40:00.123Z".
std::string utc_now_iso();

// ---- hands and conditions -------------------------------------------------------------
enum class Hand { Left, Right, Both };         // codes L R B
enum class Height { High, Middle, Low };       // codes high middle low
enum class Handedness { Right, Left, Mixed };  // codes R L M

char hand_code(Hand hand);
Hand hand_from_code(char code);  // throws std::invalid_argument naming the code
std::string height_code(Height height);
Height height_from_code(const std::string& code);
char handedness_code(Handedness handedness);
Handedness handedness_from_code(char code);

// The hands of A and B: RR RL LR LL BB (first letter: A's hand).
struct HandCombination {
  Hand a = Hand::Right;
  Hand b = Hand::Right;
  std::string code() const;
  static HandCombination from_code(const std::string& code);  // throws on anything else
  static std::vector<HandCombination> all();                  // RR RL LR LL BB
  bool operator==(const HandCombination&) const = default;
};

struct Condition {
  Id id = 0;
  HandCombination hands;
  Height height = Height::Middle;
  std::string code() const;  // "RR-high"
};

// ---- people ----------------------------------------------------------------------------
struct Participant {
  Id id = 0;
  std::string code;  // pseudonymous, unique in the study, e.g. "P07"
  double height_m = 1.70;
  Handedness handedness = Handedness::Right;
  std::string consent_date;  // ISO yyyy-mm-dd, empty when not recorded
  std::string note;
};

struct Pairing {
  Id id = 0;
  Id participant_a = 0;  // stands on the sensor's left (+x) side by convention of the plan
  Id participant_b = 0;
};

// ---- the plan --------------------------------------------------------------------------
enum class CellStatus { Pending, Recorded, Accepted, Rejected };
std::string cell_status_code(CellStatus status);  // pending recorded accepted rejected
CellStatus cell_status_from_code(const std::string& code);

struct PlanCell {
  Id id = 0;
  Id pairing_id = 0;
  Id condition_id = 0;
  int repetition = 1;  // 1-based
  int position = 0;    // order in the plan
  CellStatus status = CellStatus::Pending;
};

// ---- takes -----------------------------------------------------------------------------
enum class TakeSource { Live, Oni, Virtual, Import, Generated };
enum class TakeStatus { Recording, Complete, Interrupted };
std::string take_source_code(TakeSource source);  // live oni virtual import generated
TakeSource take_source_from_code(const std::string& code);
std::string take_status_code(TakeStatus status);  // recording complete interrupted
TakeStatus take_status_from_code(const std::string& code);

struct Take {
  Id id = 0;
  std::string key;  // unique in the study; the CSV `take` column
  std::optional<Id> plan_cell_id;
  Id participant_a = 0;
  Id participant_b = 0;
  std::optional<HandCombination> hands;  // unknown for some imports
  std::optional<Height> height;
  double fps = 30.0;
  std::string layout = "kinect_v2";
  TakeSource source = TakeSource::Virtual;
  std::string source_detail;  // free text: device URI, file name, simulator seed
  TakeStatus status = TakeStatus::Recording;
  std::string started_at;                 // ISO 8601 UTC
  std::string oni_path;                   // raw streams beside the study, empty if none
  std::optional<Id> generated_from_take;  // for generated takes: the real take
  std::optional<Id> generated_by_model;
  int frame_count = 0;  // filled by the store when read
};

// ---- annotations (append-only) ---------------------------------------------------------
enum QualityFlag : unsigned {
  kFlagTrackingGlitch = 1u << 0,
  kFlagOcclusion = 1u << 1,
  kFlagPersonsSwapped = 1u << 2,
  kFlagIncomplete = 1u << 3,
  kFlagOther = 1u << 4,
};

// Reserved annotator names.
inline constexpr const char* kSimulatorAnnotator = "simulator";   // ground truth, read-only
inline constexpr const char* kSuggestionAnnotator = "suggested";  // computed by annotate/

struct Annotation {
  Id id = 0;
  Id take_id = 0;
  std::string annotator;
  int version = 0;  // assigned by the store: 1, 2, ... per (take, annotator)
  std::optional<int> contact_frame;
  std::optional<Hand> hand_a;
  std::optional<Hand> hand_b;
  std::optional<int> trim_start;  // first frame kept
  std::optional<int> trim_end;    // last frame kept (inclusive)
  unsigned flags = 0;             // QualityFlag bits
  std::optional<bool> accepted;   // empty: not yet decided
  bool adjudicated = false;       // the version training uses when several annotators disagree
  double confidence = 1.0;        // suggestions: 0..1; people: 1
  std::string note;
  std::string created_at;  // assigned by the store (ISO 8601 UTC)
};

// ---- cleaning (non-destructive) -------------------------------------------------------
// One operation of a take's cleaning recipe. The original frames never change; the cleaned
// take is the original with the active steps replayed in `position` order (annotate/ owns
// the operations). Steps are append-only: undoing a step appends a row with `active` false
// for the same position.
struct CleaningStep {
  Id id = 0;
  Id take_id = 0;
  int position = 0;        // order in the recipe, assigned by the store when 0
  std::string operation;   // swap-persons trim fill-gaps smooth mirror
  std::string parameters;  // JSON
  std::string annotator;
  bool active = true;
  std::string created_at;  // assigned by the store
};

// ---- splits ----------------------------------------------------------------------------
enum class SplitKind { Stratified, ParticipantDisjoint };
std::string split_kind_code(SplitKind kind);  // stratified participant-disjoint
SplitKind split_kind_from_code(const std::string& code);

struct Split {
  Id id = 0;
  std::string name;
  SplitKind kind = SplitKind::Stratified;
  unsigned seed = 0;
  double test_fraction = 0.25;
  std::string created_at;
  std::vector<Id> train;  // take ids
  std::vector<Id> test;
};

// ---- training runs, models, metrics ----------------------------------------------------
// Interrupted: the training process died while running (read so when its writer is gone).
enum class RunStatus { Running, Complete, Cancelled, Failed, Interrupted };
std::string run_status_code(RunStatus status);  // running complete cancelled failed interrupted
RunStatus run_status_from_code(const std::string& code);

struct TrainingRun {
  Id id = 0;
  Id split_id = 0;
  std::string method;           // proposed lstm-abs lstm-rel no-residual vogt
  std::string hyperparameters;  // JSON
  unsigned seed = 0;
  RunStatus status = RunStatus::Running;
  std::string started_at;
  std::string finished_at;
  double seconds = 0.0;
  std::string log;
  std::string code_version;
};

struct Metric {
  Id run_id = 0;
  std::optional<Id> take_id;  // empty: the run's aggregate
  std::string name;           // rmse_cm bone_std_cm contact_frame_error hand_error_cm jerk ...
  std::string variant;        // e.g. "y0=true" or "y0=mean"; empty if none
  double value = 0.0;
};

}  // namespace pairlab
