// Long imports and exports report how far they are and can be stopped: the callback gets
// (done, total) after each unit (a file, a take) and returns false to cancel. A cancelled
// import writes nothing (its transaction is rolled back); a cancelled export leaves no folder
// and nothing changed at its destination. The studio runs them on a worker thread and keeps
// its cancel button behind the callback; the CLI draws its progress bar with it.
#pragma once

#include <functional>
#include <stdexcept>

namespace pairlab {

using Progress = std::function<bool(int done, int total)>;

// Thrown when a Progress callback said stop. Not a StudyError: nothing was wrong with the input.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled; nothing was changed") {}
};

// Calls `progress` if set and throws Cancelled when it asks to stop.
inline void report_progress(const Progress& progress, int done, int total) {
  if (progress && !progress(done, total)) throw Cancelled();
}

}  // namespace pairlab
