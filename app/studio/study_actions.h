// The study's work beyond one page, run from the window's menus and the pages' buttons: the
// plan, a split, suggestions for every take, a cleaning step on every take, import and export. Each
// calls the library code the CLI calls (dataset/plan.h, dataset/split.h, annotate/suggest_study.h,
// dataset/csv.h, formats/) on a worker with its own Study connection, reports progress, can be
// cancelled, and reloads the open document when done. One job at a time; a second is refused with a
// message.
#pragma once

#include <QMap>
#include <QObject>
#include <QString>
#include <optional>
#include <vector>

#include "dataset/plan.h"
#include "dataset/plan_change.h"
#include "dataset/split.h"
#include "dataset/types.h"

class QWidget;

namespace pairlab::studio {

class BackgroundTask;
class StudyDocument;

// Import and export formats, by the CLI's --format codes, from formats/format_table.h.
QStringList importFormats();
QStringList exportFormats();

struct ImportRequest {
  QString format = QStringLiteral("csv");
  QString path;             // a folder (csv), files or a folder (ntu, eaf)
  QStringList ntu_actions;  // "A058" ...; empty: all
  bool skip_damaged = false;
};

struct ExportRequest {
  QString format = QStringLiteral("csv");
  QString folder;  // must not exist yet: a cancelled export removes what it wrote
  bool with_notes = false;
  QMap<QString, QString> options;  // the format's own (formats::Format::export_options)
};

class StudyActions : public QObject {
  Q_OBJECT
 public:
  // `dialogs`: the parent of the error boxes.
  explicit StudyActions(QWidget* dialogs, QObject* parent = nullptr);
  void setDocument(StudyDocument* document);
  BackgroundTask* task() const { return task_; }
  bool busy() const;

  // Each returns false (with an error box) when it cannot start: no study, a job running.
  bool makePlan(PairingRule pairing, int repetitions, std::optional<int> total = {});
  // Extends or re-plans the study's plan (dataset/plan_change.h), as `pairlab plan --extend`
  // and `--replan` do.
  bool changePlan(const PlanUpdate& update);
  bool makeSplit(const SplitOptions& options);
  bool suggestAll();
  // Adds one cleaning step to every take's recipe under `annotator`, all takes or none, as
  // `pairlab clean STUDY --every-take` does (annotate/recipe.h); the recorded frames never change.
  bool cleanEveryTake(const CleaningStep& step, const QString& annotator);
  bool importInto(const ImportRequest& request);
  bool exportTo(const ExportRequest& request);
  void cancel();

  // Dialogs in front of the jobs (modal; object names planDialog, splitDialog, importDialog,
  // exportDialog); they start the job on OK. askPlan makes a plan, or extends or re-plans the
  // one there is (the same dialog, titled "Extend plan").
  void askPlan();
  void askSplit();
  void askImport();
  void askExport();
  // Study > Clean every take…: fill gaps or smooth (dialog cleanEveryTakeDialog), the annotator
  // the Clips page remembers.
  void askCleanEveryTake();

 signals:
  // One line for the status bar: what the job did ("planned 30 takes over 2 pairings").
  void done(const QString& summary);
  void failed(const QString& message);
  void cancelled(const QString& what);
  void splitsChanged();

 private:
  bool ready(const QString& what);
  void askPlanChange();
  QWidget* dialogs_;
  StudyDocument* document_ = nullptr;
  BackgroundTask* task_;
  QString running_;  // what the job is, for messages
};

}  // namespace pairlab::studio
