// What a participant code or an annotator name may be. These are typed by people and then end up
// in CSV cells, file names, logs and table cells, so they are restricted on input to a safe
// alphabet (ASCII letters, digits, `_`, `-`, `.`), do not start with `.` or `-` (no hidden files,
// no option look-alikes, no spreadsheet formula), and are bounded. The store refuses anything
// else; the studio shows the same sentences before it tries.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "dataset/types.h"

namespace pairlab {

inline constexpr std::size_t kMaxParticipantCodeLength = 32;
inline constexpr std::size_t kMaxAnnotatorNameLength = 64;
// A take key becomes a file name in every export (NTU, BVH, C3D, EAF, CSV): bounded well below
// a file system's 255 bytes, with room for the suffix an export adds.
inline constexpr std::size_t kMaxTakeKeyLength = 128;
// Standing heights (metres, both inclusive) a participant may have: the one range the store,
// the CSV import, the CLI and the studio's dialog all apply.
inline constexpr double kMinBodyHeightM = 1.0;
inline constexpr double kMaxBodyHeightM = 2.3;

// Why `text` cannot be a name of this kind, as one sentence naming it (`what` is e.g.
// "participant code"); nullopt when it can.
std::optional<std::string> name_problem(const std::string& text, const std::string& what,
                                        std::size_t max_length);

// Why `key` cannot be a take key, or nullopt. Keys come from other tools (NTU file names, CSV
// columns) and may hold spaces or a '/' (every export maps those to '_' in file names), but not a
// control character (a newline splits every line the key is shown on), not space at either end,
// and at most kMaxTakeKeyLength bytes (300 made every NTU/BVH/C3D/EAF export fail). Every take is
// begun through Study::begin_take, which refuses what this refuses.
std::optional<std::string> take_key_problem(const std::string& key);

// Whether `name` is one of the annotator names PairLab writes itself (the simulator's ground
// truth, the suggestions), ignoring case: "Simulator" would pass for the ground truth in a table.
bool is_reserved_annotator(const std::string& name);
// ASCII letters compared without case, the rest byte for byte: how codes and names clash.
bool same_ignoring_case(const std::string& a, const std::string& b);

// A real calendar date written yyyy-mm-dd (2026-02-30 and 2026-13-45 are not).
bool is_calendar_date(const std::string& text);

// Every reason this participant alone cannot be stored (code, height, consent date), one
// sentence each; empty when it can.
std::vector<std::string> participant_problems(const Participant& participant);

// The same, and the code must not be taken by another of `existing` (the study's
// participants), ignoring case, so "p07" cannot sneak in beside "P07". The candidate's own row
// (same non-zero id) is skipped, so editing a participant keeps its code. The store refuses
// with the first of these; the studio's dialog lists them all before it tries.
std::vector<std::string> participant_problems(const Participant& candidate,
                                              const std::vector<Participant>& existing);

}  // namespace pairlab
