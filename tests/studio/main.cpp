// studio_test: every QTest class of the studio in one program, on the offscreen platform.
#include <QApplication>
#include <QFileInfo>
#include <QSettings>
#include <QTemporaryDir>
#include <QtTest>

#include "tests/studio/clips_test.h"
#include "tests/studio/drafts_test.h"
#include "tests/studio/session_test.h"
#include "tests/studio/train_test.h"
#include "tests/studio/widgets_test.h"
#include "tests/studio/window_test.h"
#include "tests/studio/workflow_test.h"

int main(int argc, char** argv) {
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

  int failures = 0;
  {
    pairlab::studio::testing::WidgetsTest test;
    failures += QTest::qExec(&test, argc, argv);
  }
  {
    pairlab::studio::testing::WindowTest test;
    failures += QTest::qExec(&test, argc, argv);
  }
  {
    pairlab::studio::testing::ClipsTest test;
    failures += QTest::qExec(&test, argc, argv);
  }
  {
    pairlab::studio::testing::WorkflowTest test;
    failures += QTest::qExec(&test, argc, argv);
  }
  {
    pairlab::studio::testing::DraftsTest test;
    failures += QTest::qExec(&test, argc, argv);
  }
  {
    pairlab::studio::testing::SessionTest test;
    failures += QTest::qExec(&test, argc, argv);
  }
  {
    pairlab::studio::testing::TrainTest test;
    failures += QTest::qExec(&test, argc, argv);
  }
  return failures == 0 ? 0 : 1;
}
