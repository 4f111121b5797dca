#include "app/studio/server_connection.h"

#include "app/studio/background_task.h"
#include "dataset/study.h"
#include "dataset/study_location.h"

namespace pairlab::studio {

ServerConnection::ServerConnection(QObject* parent)
    : QObject(parent), task_(new BackgroundTask(this)) {
  timer_.setInterval(kInterval);
  connect(&timer_, &QTimer::timeout, this, &ServerConnection::probe);
  connect(task_, &BackgroundTask::failed, this, [this](const QString& message) {
    if (!location_.isEmpty() && probing_ == location_) set(State::Lost, message);
  });
}

void ServerConnection::follow(const QString& location) {
  location_ = location;
  timer_.stop();
  if (location.isEmpty()) {
    set(State::None, {});
    return;
  }
  if (!StudyLocation::is_server_text(location.toStdString())) {
    set(State::File, {});
    return;
  }
  set(State::Connected, {});  // it was just opened
  timer_.start();
}

void ServerConnection::probe() {
  if (task_->running()) return;  // a server that hangs answers one probe at a time
  const std::string location = location_.toStdString();
  probing_ = location_;
  const QString probed = location_;
  task_->run<bool>(
      [location](TaskContext&) {
        Study::open(location, StudyAccess::ReadOnly);
        return true;
      },
      [this, probed](bool) {
        if (probed == location_) set(State::Connected, {});
      });
}

void ServerConnection::set(State state, const QString& reason) {
  if (state == state_ && reason == reason_) return;
  state_ = state;
  reason_ = reason;
  emit stateChanged(state, reason);
}

}  // namespace pairlab::studio
