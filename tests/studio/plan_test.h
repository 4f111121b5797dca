// A plan that changes after the first day, in the window: a participant who joins is added to
// the plan with Extend plan… (Participants and Grid pages), a re-plan that would remove a cell
// with a take is refused in the dialog before anything is written, and an unused participant
// is deleted from the Participants page while one with takes is refused naming them.
#pragma once

#include <QObject>
#include <QTemporaryDir>
#include <filesystem>
#include <memory>

#include "app/studio/main_window.h"

namespace pairlab::studio::testing {

class PlanTest : public QObject {
  Q_OBJECT
 private slots:
  void init();
  void cleanup();
  void extendPlanAddsTheNewcomersPairingsAndKeepsTheRecordedCells();
  void replanThatWouldRemoveACellWithATakeIsRefusedInTheDialog();
  void participantsPageDeletesAnUnusedParticipantAndRefusesOneWithTakes();
  void participantButtonsStayPutWhenThePlanButtonComesAndChanges();

 private:
  void open(const std::filesystem::path& path);
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<MainWindow> window_;
};

}  // namespace pairlab::studio::testing
