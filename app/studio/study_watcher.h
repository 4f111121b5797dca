// Notices what other processes write into the open study (a CLI `simulate`, a second
// annotator's station, a recorder, a training run): every kInterval a worker reads the study's
// change_summary() through a read-only connection of its own and, when a part of it differs
// from the last reading, changed() names the parts the window should read again. Never on the
// GUI thread; a study that cannot be read (a server gone) is left to ServerConnection to report.
#pragma once

#include <QFlags>
#include <QObject>
#include <QString>
#include <QTimer>
#include <chrono>
#include <memory>

namespace pairlab::studio {

class BackgroundTask;

class StudyWatcher : public QObject {
  Q_OBJECT
 public:
  static constexpr std::chrono::milliseconds kInterval{1500};
  enum Part {
    Participants = 1,
    Plan = 2,
    Takes = 4,
    Annotations = 8,
    Training = 16,
  };
  Q_DECLARE_FLAGS(Parts, Part)

  explicit StudyWatcher(QObject* parent = nullptr);
  ~StudyWatcher() override;
  // The open study's location; empty stops watching.
  void follow(const QString& location);

 signals:
  void changed(pairlab::studio::StudyWatcher::Parts parts);

 private:
  void probe();

  struct Probe;  // the worker's connection and the last reading, shared with the worker
  std::shared_ptr<Probe> probe_;
  QTimer timer_;
  BackgroundTask* task_;
};

}  // namespace pairlab::studio

Q_DECLARE_OPERATORS_FOR_FLAGS(pairlab::studio::StudyWatcher::Parts)
