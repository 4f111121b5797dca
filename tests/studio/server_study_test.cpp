#include "tests/studio/server_study_test.h"

#include <sys/stat.h>
#include <unistd.h>

#include <QApplication>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QSettings>
#include <QTimer>
#include <QtTest>
#include <cstdlib>
#include <fstream>

#include "app/studio/main_window.h"
#include "app/studio/server_study_dialog.h"
#include "app/studio/study_settings.h"
#include "dataset/study.h"
#include "tests/studio/modal.h"

namespace pairlab::studio::testing {
namespace {

constexpr int kWaitMs = 30000;

QString script() {
  return QStringLiteral(PAIRLAB_TEST_SOURCE_DIR) + QStringLiteral("/scripts/pg-cluster.sh");
}

int run(const QString& command) {
  return std::system((command + QStringLiteral(" >/dev/null 2>&1")).toLocal8Bit().constData());
}

}  // namespace

void ServerStudyTest::initTestCase() {
  if (run(QStringLiteral("'%1' bindir").arg(script())) != 0) {
    QSKIP("the PostgreSQL server programs are not installed (scripts/install-deps.sh)");
  }
  cluster_ = QDir::tempPath() + QStringLiteral("/pairlab_studio_pg_%1").arg(::getpid());
  QCOMPARE(run(QStringLiteral("'%1' start '%2'").arg(script(), cluster_)), 0);
  started_ = true;
  std::ifstream env((cluster_ + QStringLiteral("/env")).toStdString());
  for (std::string line; std::getline(env, line);) {
    if (line.rfind("PAIRLAB_TEST_PG_URI=", 0) == 0) uri_ = QString::fromStdString(line.substr(20));
    if (line.rfind("PGPASSFILE=", 0) == 0) ::setenv("PGPASSFILE", line.substr(11).c_str(), 1);
  }
  QVERIFY(!uri_.isEmpty());
  uri_ += QStringLiteral("?options=-csearch_path%3Dstudio");
  StudyInfo info;
  info.name = "lab-study";
  Study study = Study::create(uri_.toStdString(), info);
  Participant p;
  p.code = "P01";
  p.height_m = 1.7;
  study.add_participant(p);
}

void ServerStudyTest::cleanupTestCase() {
  if (started_) run(QStringLiteral("'%1' stop '%2'").arg(script(), cluster_));
}

void ServerStudyTest::theDialogRefusesAPasswordAndAFilePath() {
  ServerStudyDialog dialog;
  auto* open = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Open);
  auto* problem = dialog.findChild<QLabel*>(QStringLiteral("serverLocationProblem"));
  QVERIFY(!open->isEnabled());
  dialog.locationEdit()->setText(QStringLiteral("postgresql://ana:secret@lab-server/pairlab"));
  QVERIFY(!open->isEnabled());
  QVERIFY2(problem->text().contains(QStringLiteral("~/.pgpass")), qPrintable(problem->text()));
  QVERIFY2(!problem->text().contains(QStringLiteral("secret")), "the password was echoed");
  dialog.locationEdit()->setText(QStringLiteral("/home/ana/study.pairlab"));
  QVERIFY(!open->isEnabled());
  QVERIFY(problem->text().contains(QStringLiteral("postgresql://")));
  dialog.locationEdit()->setText(uri_);
  QVERIFY(open->isEnabled());
  QVERIFY(problem->text().isEmpty());
}

// The hostile tester's spellings (a percent-encoded keyword, the keyword form): the study is
// not opened, and neither the status bar nor studio.conf (600) ever holds the secret.
void ServerStudyTest::aPasswordInTheLocationReachesNeitherTheStatusBarNorTheSettings() {
  keepSettingsPrivate();
  const QString secret = QStringLiteral("SeCrEt1x");
  MainWindow window;
  window.show();
  auto* status = window.findChild<QLabel*>(QStringLiteral("statusText"));
  QVERIFY(status);
  QStringList shown;
  for (const QString& location :
       {uri_ + QStringLiteral("&pass%77ord=") + secret,
        uri_ + QStringLiteral("&%70assword=") + secret,
        QStringLiteral("host=127.0.0.1 dbname=postgres password=") + secret}) {
    // The refusal is a message box: answered, and its text kept to look at.
    // Deletes itself once it has answered; a guard for when nothing asked.
    QPointer<QTimer> answer = whenModal([](QWidget*) { return true; },
                                        [&shown](QWidget* modal) {
                                          if (auto* box = qobject_cast<QMessageBox*>(modal)) {
                                            shown << box->text() + box->informativeText();
                                          }
                                          modal->close();
                                        });
    window.openStudy(location);
    QTRY_VERIFY_WITH_TIMEOUT(
        !shown.isEmpty() || !status->text().startsWith(QStringLiteral("Opening")), kWaitMs);
    shown << status->text();
    QVERIFY2(!status->text().contains(secret), qPrintable(status->text()));
    delete answer.data();
  }
  for (const QString& text : shown) QVERIFY2(!text.contains(secret), qPrintable(text));
  QSettings().sync();
  const QString file = QSettings().fileName();
  std::ifstream in(file.toStdString());
  const std::string conf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  QVERIFY2(conf.find(secret.toStdString()) == std::string::npos, conf.c_str());
  QVERIFY2(conf.find("SeCrEt") == std::string::npos, conf.c_str());
  struct stat st {};
  QCOMPARE(::stat(file.toLocal8Bit().constData(), &st), 0);
  QCOMPARE(st.st_mode & 0777, 0600u);
}

void ServerStudyTest::aServerStudyOpensShowsConnectedAndSaysWhenTheServerGoesAway() {
  MainWindow window;
  window.show();
  auto* state = window.findChild<QLabel*>(QStringLiteral("connectionState"));
  auto* status = window.findChild<QLabel*>(QStringLiteral("statusText"));
  QVERIFY(state && status);
  QVERIFY(!state->isVisible());
  QSignalSpy opened(&window, &MainWindow::studyOpened);
  // The user's way in: File > Open server study, the location typed, Open.
  QTimer::singleShot(0, this, [this] {
    auto* dialog = qobject_cast<ServerStudyDialog*>(QApplication::activeModalWidget());
    QVERIFY(dialog);
    QTest::keyClicks(dialog->locationEdit(), uri_);
    dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Open)->click();
  });
  window.findChild<QAction*>(QStringLiteral("openServerStudyAction"))->trigger();
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  QCOMPARE(opened.first().first().toString(), uri_);
  QVERIFY(window.windowTitle().contains(QStringLiteral("lab-study")));
  QVERIFY(state->isVisible());
  QCOMPARE(state->text(), QStringLiteral("Server connected"));

  QCOMPARE(run(QStringLiteral("'%1' stop '%2'").arg(script(), cluster_)), 0);
  started_ = false;
  QTRY_COMPARE_WITH_TIMEOUT(state->text(), QStringLiteral("Server unreachable"), kWaitMs);
  QVERIFY2(status->text().contains(QStringLiteral("The server went away")),
           qPrintable(status->text()));
  QVERIFY(status->text().contains(QStringLiteral("What was saved is on the server")));
  QVERIFY(!state->toolTip().isEmpty());
}

}  // namespace pairlab::studio::testing
