// studio_test: every QTest class of the studio in one program, on the offscreen platform.
#include <execinfo.h>
#include <unistd.h>

#include <QApplication>
#include <QFileInfo>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>
#include <csignal>
#include <cstdio>

#include "tests/studio/busy_study_test.h"
#include "tests/studio/clips_test.h"
#include "tests/studio/default_pretrain_test.h"
#include "tests/studio/drafts_test.h"
#include "tests/studio/live_test.h"
#include "tests/studio/long_runs_test.h"
#include "tests/studio/modal.h"
#include "tests/studio/new_study_test.h"
#include "tests/studio/plan_test.h"
#include "tests/studio/reload_test.h"
#include "tests/studio/screen_test.h"
#include "tests/studio/server_study_test.h"
#include "tests/studio/session_test.h"
#include "tests/studio/take_versions_test.h"
#include "tests/studio/train_test.h"
#include "tests/studio/widgets_test.h"
#include "tests/studio/window_test.h"
#include "tests/studio/workflow_test.h"

namespace {

// A crash in the suite says where it was: the stack on stderr, then the signal's own ending.
void print_stack_and_die(int signal) {
  void* frames[64];
  const int n = backtrace(frames, 64);
  const char message[] = "studio_test: crashed; the stack:\n";
  (void)!write(STDERR_FILENO, message, sizeof message - 1);
  backtrace_symbols_fd(frames, n, STDERR_FILENO);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGSEGV, print_stack_and_die);
  std::signal(SIGABRT, print_stack_and_die);
  qputenv("QT_QPA_PLATFORM",
          qgetenv("QT_QPA_PLATFORM").isEmpty() ? "offscreen" : qgetenv("QT_QPA_PLATFORM"));
  QApplication app(argc, argv);
  // Recent files and other settings go to a throw-away folder, never the user's.
  QTemporaryDir settings_dir;
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, settings_dir.path());
  QApplication::setOrganizationName(QStringLiteral("PairLabTest"));
  QApplication::setApplicationName(QStringLiteral("studio_test"));

  // The studio process DraftsTest kills: `studio_test --crash-child STUDY TAKE`. Its settings
  // go beside the study, which the test removes (a killed process cleans up nothing).
  if (argc == 4 && QString::fromLocal8Bit(argv[1]) == QStringLiteral("--crash-child")) {
    const QString study = QString::fromLocal8Bit(argv[2]);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
                       QFileInfo(study).absolutePath() + QStringLiteral("/child-settings"));
    return pairlab::studio::testing::runCrashChild(study, QString(argv[3]).toLongLong());
  }

  // Longer than any test waits for anything, well inside ctest's 300 s.
  pairlab::studio::testing::closeModalsLeftUnanswered(90000);

  // PAIRLAB_STUDIO_TESTS=SessionTest,LiveTest runs only those classes (a quicker loop).
  const QStringList only = QString::fromLocal8Bit(qgetenv("PAIRLAB_STUDIO_TESTS"))
                               .split(QLatin1Char(','), Qt::SkipEmptyParts);
  int failures = 0;
  QStringList known;
  // Every class run here is also listed in tests/studio/CMakeLists.txt, one ctest test each.
  auto run = [&](auto&& test, const char* name) {
    known << QLatin1String(name);
    if (only.isEmpty() || only.contains(QLatin1String(name)))
      failures += QTest::qExec(&test, argc, argv);
  };
  using namespace pairlab::studio::testing;
  run(WidgetsTest{}, "WidgetsTest");
  run(WindowTest{}, "WindowTest");
  run(ClipsTest{}, "ClipsTest");
  run(WorkflowTest{}, "WorkflowTest");
  run(NewStudyTest{}, "NewStudyTest");
  run(PlanTest{}, "PlanTest");
  run(DraftsTest{}, "DraftsTest");
  run(BusyStudyTest{}, "BusyStudyTest");
  run(TakeVersionsTest{}, "TakeVersionsTest");
  run(SessionTest{}, "SessionTest");
  run(TrainTest{}, "TrainTest");
  run(DefaultPretrainTest{}, "DefaultPretrainTest");
  run(LiveTest{}, "LiveTest");
  run(LongRunsTest{}, "LongRunsTest");
  run(ReloadTest{}, "ReloadTest");
  run(ServerStudyTest{}, "ServerStudyTest");
  // Only on the X screens tests/studio/on_screen.sh makes (the offscreen platform has no frames).
  if (only.contains(QStringLiteral("ScreenTest"))) run(ScreenTest{}, "ScreenTest");
  for (const QString& name : only) {
    if (known.contains(name)) continue;
    std::fprintf(stderr, "studio_test: no test class %s (PAIRLAB_STUDIO_TESTS)\n",
                 name.toLocal8Bit().constData());
    ++failures;
  }
  return failures == 0 ? 0 : 1;
}
