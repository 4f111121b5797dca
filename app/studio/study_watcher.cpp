#include "app/studio/study_watcher.h"

#include <optional>
#include <string>

#include "app/studio/background_task.h"
#include "dataset/study.h"

namespace pairlab::studio {

// The connection lives across probes (opening a study checks its file, which a probe every
// second and a half should not repeat) and is used by one probe at a time, each on its worker;
// only the worker touches it.
struct StudyWatcher::Probe {
  std::string location;
  std::optional<Study> study;
  std::optional<Study::ChangeSummary> seen;  // the last reading
};

namespace {
StudyWatcher::Parts differences(const Study::ChangeSummary& a, const Study::ChangeSummary& b) {
  StudyWatcher::Parts parts;
  if (a.participants != b.participants) parts |= StudyWatcher::Participants;
  if (a.plan != b.plan) parts |= StudyWatcher::Plan;
  if (a.takes != b.takes) parts |= StudyWatcher::Takes;
  if (a.annotations != b.annotations) parts |= StudyWatcher::Annotations;
  if (a.training != b.training) parts |= StudyWatcher::Training;
  return parts;
}
}  // namespace

StudyWatcher::StudyWatcher(QObject* parent) : QObject(parent), task_(new BackgroundTask(this)) {
  timer_.setInterval(kInterval);
  connect(&timer_, &QTimer::timeout, this, &StudyWatcher::probe);
}

StudyWatcher::~StudyWatcher() = default;

void StudyWatcher::follow(const QString& location) {
  timer_.stop();
  probe_.reset();
  if (location.isEmpty()) return;
  probe_ = std::make_shared<Probe>();
  probe_->location = location.toStdString();
  timer_.start();
  probe();  // the first reading: the study as it was just opened
}

void StudyWatcher::probe() {
  if (!probe_ || task_->running()) return;  // one probe at a time, however slow the disk
  auto probe = probe_;
  task_->run<int>(
      [probe](TaskContext&) {
        try {
          if (!probe->study)
            probe->study.emplace(Study::open(probe->location, StudyAccess::ReadOnly));
          Study::ChangeSummary now = probe->study->change_summary();
          const Parts parts = probe->seen ? differences(*probe->seen, now) : Parts();
          probe->seen = std::move(now);
          return static_cast<int>(parts);
        } catch (...) {
          // The file moved, the server went away: the next probe opens it again. Reporting
          // the failure is ServerConnection's and the pages' (the watch only reads).
          probe->study.reset();
          return 0;
        }
      },
      [this, probe](int parts) {
        if (parts != 0 && probe == probe_) emit changed(Parts(parts));
      });
}

}  // namespace pairlab::studio
