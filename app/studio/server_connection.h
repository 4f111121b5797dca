// Whether the server of the open study can still be reached. Every kInterval a fresh read-only
// connection is opened on a BackgroundTask (never on the GUI thread); the first failure turns
// the state to Lost with the server's reason, the next success back to Connected. A study
// file has no connection to lose (state File).
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <chrono>

namespace pairlab::studio {

class BackgroundTask;

class ServerConnection : public QObject {
  Q_OBJECT
 public:
  enum class State { None, File, Connected, Lost };
  static constexpr std::chrono::milliseconds kInterval{3000};

  explicit ServerConnection(QObject* parent = nullptr);
  // The open study's location (a path or a postgresql:// URI); empty when none is open.
  void follow(const QString& location);
  State state() const { return state_; }
  QString reason() const { return reason_; }

 signals:
  void stateChanged(pairlab::studio::ServerConnection::State state, const QString& reason);

 private:
  void probe();
  void set(State state, const QString& reason);
  QString location_;
  QString probing_;  // the location of the probe running now
  State state_ = State::None;
  QString reason_;
  QTimer timer_;
  BackgroundTask* task_;
};

}  // namespace pairlab::studio
