// File > Open server study on a real PostgreSQL server (a private cluster of this test,
// scripts/pg-cluster.sh): the dialog refuses a password, the study opens, the status bar says
// the server is connected, and says clearly when the server goes away.
#pragma once

#include <QObject>
#include <QString>

namespace pairlab::studio::testing {

class ServerStudyTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void cleanupTestCase();
  void theDialogRefusesAPasswordAndAFilePath();
  void aPasswordInTheLocationReachesNeitherTheStatusBarNorTheSettings();
  void aServerStudyOpensShowsConnectedAndSaysWhenTheServerGoesAway();  // stops the server

 private:
  QString cluster_;
  QString uri_;
  bool started_ = false;
};

}  // namespace pairlab::studio::testing
