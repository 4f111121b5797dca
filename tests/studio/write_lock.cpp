#include "tests/studio/write_lock.h"

#include <QDeadlineTimer>

namespace pairlab::studio::testing {

WriteLock::WriteLock(const std::filesystem::path& study) {
  // stdbuf: the shell's stdout is a pipe, fully buffered otherwise, and "locked" must arrive
  // while it still holds the lock. -bail: a BEGIN that failed never prints "locked".
  shell_.start(QStringLiteral("stdbuf"),
               {QStringLiteral("-oL"), QStringLiteral("sqlite3"), QStringLiteral("-batch"),
                QStringLiteral("-bail"), QString::fromStdString(study.string())});
  if (!shell_.waitForStarted(10000)) return;
  // .timeout: a writer of the studio's own (a recorder's commit) is waited for, not failed.
  shell_.write(".timeout 10000\nBEGIN IMMEDIATE;\nSELECT 'locked';\n");
  QByteArray out;
  const QDeadlineTimer deadline(20000);
  while (!out.contains("locked") && !deadline.hasExpired() && shell_.state() == QProcess::Running) {
    shell_.waitForReadyRead(static_cast<int>(deadline.remainingTime()));
    out += shell_.readAllStandardOutput();
  }
  held_ = out.contains("locked");
}

WriteLock::~WriteLock() {
  release();
  // A shell that does not end (it never should) is not left behind.
  if (!shell_.waitForFinished(10000)) shell_.kill();
  shell_.waitForFinished(1000);
}

void WriteLock::release() {
  if (shell_.state() != QProcess::Running) return;
  shell_.write("COMMIT;\n.quit\n");
  shell_.closeWriteChannel();
}

}  // namespace pairlab::studio::testing
