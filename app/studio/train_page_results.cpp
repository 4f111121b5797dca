// The Train page's view of the study: its splits (and deleting one), the label census, the runs
// and table 1, a stored run's curve, and the paper's figure 7 played back.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QToolButton>
#include <QVBoxLayout>
#include <atomic>
#include <limits>
#include <map>
#include <mutex>
#include <stop_token>

#include "annotate/label_policy.h"
#include "annotate/training_set.h"
#include "app/studio/background_task.h"
#include "app/studio/label_remedy.h"
#include "app/studio/learning_curve_view.h"
#include "app/studio/loss_chart.h"
#include "app/studio/results_model.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_document.h"
#include "app/studio/timeline.h"
#include "app/studio/train_page.h"
#include "app/studio/train_page_form.h"
#include "app/studio/train_page_parts.h"
#include "app/studio/wheel_guard.h"
#include "dataset/errors.h"
#include "dataset/layout.h"
#include "trainer/contact_frame.h"
#include "trainer/crossval.h"
#include "trainer/generator.h"
#include "trainer/metrics.h"
#include "trainer/report.h"
#include "trainer/study_runs.h"
#include "trainer/train_workspace.h"

namespace pairlab::studio {

void TrainPage::reloadSplits() {
  fillSplits();
  setIdle(!training());
  if (document_ && split_->count() > 0 && !training()) status_->setText(tr("Idle."));
}

void TrainPage::reloadStudy() {
  if (training()) return;
  fillSplits();  // the status line keeps what the last run said
  setIdle(true);
  fillRuns();
  refreshResults();
}

void TrainPage::fillSplits() {
  const QVariant keep = split_->currentData();
  split_->clear();
  if (!document_) return;
  try {
    for (const auto& s : document_->study().splits())
      split_->addItem(QStringLiteral("%1 (%2 train / %3 test)")
                          .arg(QString::fromStdString(s.name))
                          .arg(s.train.size())
                          .arg(s.test.size()),
                      QString::fromStdString(s.name));
  } catch (const std::exception& e) {
    showError(this, tr("Cannot read the splits"), QString::fromUtf8(e.what()));
  }
  if (const int again = split_->findData(keep); again >= 0) split_->setCurrentIndex(again);
  if (split_->count() == 0)
    status_->setText(tr("The study has no split; make one first (Study > Make split…)."));
}

void TrainPage::fillLabels() {
  const QVariant keep = labels_->currentData();
  const QSignalBlocker quiet(labels_);  // one count after the list is complete
  labels_->clear();
  for (const auto& p : annotate::general_label_policies())
    labels_->addItem(QString::fromStdString(p.code()), QString::fromStdString(p.code()));
  if (document_) {
    try {
      for (const auto& name : document_->study().annotators()) {
        if (name == kSimulatorAnnotator || name == kSuggestionAnnotator) continue;
        const std::string code = annotate::LabelPolicy::annotator_named(name).code();
        labels_->addItem(QString::fromStdString(code), QString::fromStdString(code));
      }
    } catch (const std::exception& e) {
      showError(this, tr("Cannot read the annotators"), QString::fromUtf8(e.what()));
    }
  }
  for (int i = 0; i < labels_->count(); ++i) {
    labels_->setItemData(i,
                         QString::fromStdString(annotate::LabelPolicy::from_code(
                                                    labels_->itemData(i).toString().toStdString())
                                                    .description()),
                         Qt::ToolTipRole);
  }
  const int again = labels_->findData(keep);
  labels_->setCurrentIndex(again >= 0 ? again : 0);
}

annotate::LabelPolicy TrainPage::labelPolicy() const {
  return labels_->currentIndex() < 0
             ? annotate::LabelPolicy{}
             : annotate::LabelPolicy::from_code(labels_->currentData().toString().toStdString());
}

void TrainPage::countLabels() {
  census_again_ = false;
  if (!document_ || split_->currentIndex() < 0) {
    census_->clear();
    hyper_form_->setTrainingTakes(std::nullopt);
    return;
  }
  if (census_task_->running()) {
    census_again_ = true;
    return;
  }
  const auto path = document_->path();
  const std::string split = split_->currentData().toString().toStdString();
  const annotate::LabelPolicy labels = labelPolicy();
  census_->setText(tr("Counting the labelled training takes…"));
  // Until counted, the form shows the values as asked: the study's size decides some of them.
  hyper_form_->setTrainingTakes(std::nullopt);
  // The text, and the takes a run trains on: those of the split with labels.
  census_task_->run<std::pair<QString, int>>(
      [path, split, labels](TaskContext&) {
        Study study = Study::open(path);
        const auto s = study.find_split(split);
        if (!s) throw RefusedInput("no split named '" + split + "'");
        const auto census = annotate::label_census(study, s->train, labels);
        QString text = QObject::tr("%1 of %2 training takes have labels (%3).")
                           .arg(census.labelled)
                           .arg(s->train.size())
                           .arg(QString::fromStdString(labels.description()));
        if (!census.skipped.empty()) {
          text +=
              QObject::tr("\n%1 left out: %2.")
                  .arg(census.skipped.size())
                  .arg(QString::fromStdString(annotate::left_out_summary(census.skipped, labels)));
          const QString fix = labelRemedy(census.skipped, labels);
          if (!fix.isEmpty()) text += QObject::tr("\nTo fix: %1.").arg(fix);
        }
        return std::pair(text, census.labelled);
      },
      [this](std::pair<QString, int> counted) {
        census_->setText(counted.first);
        hyper_form_->setTrainingTakes(counted.second);
        emit censusReady();
      });
}

void TrainPage::fillRuns() {
  const QVariant keep = run_->currentData();
  const QSignalBlocker quiet(run_);  // one refresh once the list is complete
  run_->clear();
  if (!document_) return;
  try {
    for (const auto& r : document_->study().runs()) {
      if (r.status != RunStatus::Complete && r.status != RunStatus::Cancelled) continue;
      // Split, labels, epochs and RMSE tell five "proposed seed 1" runs apart.
      run_->addItem(QString::fromStdString(trainer::run_description(document_->study(), r)),
                    QVariant::fromValue<qlonglong>(r.id));
    }
  } catch (const std::exception& e) {
    showError(this, tr("Cannot read the runs"), QString::fromUtf8(e.what()));
  }
  const int again = run_->findData(keep);
  run_->setCurrentIndex(again >= 0 ? again : run_->count() - 1);
  fillTakes();
  showStoredCurve();
}

void TrainPage::fillTakes() {
  take_->clear();
  if (document_ && run_->currentIndex() >= 0) {
    try {
      Study& study = document_->study();
      const auto run = study.run(run_->currentData().toLongLong());
      for (Id id : study.split(run.split_id).test)
        take_->addItem(QString::fromStdString(study.take(id).key),
                       QVariant::fromValue<qlonglong>(id));
    } catch (const std::exception& e) {
      showError(this, tr("Cannot read the run's split"), QString::fromUtf8(e.what()));
    }
  }
  show_->setEnabled(document_ && take_->count() > 0);
}

void TrainPage::refreshResults() {
  if (!document_) {
    workspace_->set_results({});
    results_model_->reset();
    learning_curve_->setCrossvals({});
    return;
  }
  try {
    workspace_->set_results(trainer::report_table(document_->study()));
    results_model_->reset();
    learning_curve_->setCrossvals(trainer::stored_crossvals(document_->study()));
  } catch (const std::exception& e) {
    showError(this, tr("Cannot read the results"), QString::fromUtf8(e.what()));
  }
}

void TrainPage::showStoredCurve() {
  if (!document_ || training() || run_->currentIndex() < 0) return;
  const Id run = run_->currentData().toLongLong();
  workspace_->select_run(run);
  try {
    workspace_->set_curve(trainer::run_loss_curve(document_->study(), run));
    const auto& curve = workspace_->curve();
    chart_->setCurve(curve, curve.empty() ? tr("Run #%1: no curve stored (an older run)").arg(run)
                                          : tr("Run #%1").arg(run));
  } catch (const std::exception& e) {
    showError(this, tr("Cannot read the run's curve"), QString::fromUtf8(e.what()));
  }
  emit curveShown();
}

void TrainPage::showPlayback() {
  if (!document_ || take_->currentIndex() < 0 || run_->currentIndex() < 0) return;
  if (play_task_->running()) return;
  const auto path = document_->path();
  const Id run = run_->currentData().toLongLong();
  const Id take = take_->currentData().toLongLong();
  playback_info_->setText(tr("Generating…"));
  play_task_->run<std::shared_ptr<Playback>>(
      [path, run, take](TaskContext&) {
        Study study = Study::open(path);
        const trainer::Model model = trainer::load_run_model(study, run);
        // The take as the run was tested on it: its labels, cleaned and trimmed.
        const auto set =
            annotate::training_set(study, {take}, trainer::run_label_policy(study.run(run)));
        const auto clips = trainer::clips_of(set);
        if (clips.empty())
          throw RefusedInput("take " + std::to_string(take) + " has no usable clip" +
                             (set.skipped.empty() ? "" : ": " + set.skipped.front().reason));
        const auto& clip = clips.front();
        auto p = std::make_shared<Playback>();
        p->layout = model.layout;
        p->take_key = clip.take_key;
        p->input = clip.input;
        p->target = clip.target;
        p->generated = trainer::generate_clip(model, clip, trainer::StartPose::TrueFirstFrame);
        const Layout& layout = layout_by_name(model.layout);
        p->true_contact = trainer::clip_contact_frame(layout, clip, clip.target);
        p->generated_contact = trainer::clip_contact_frame(layout, clip, p->generated);
        return p;
      },
      [this](std::shared_ptr<Playback> p) {
        playback_ = std::make_unique<Playback>(std::move(*p));
        view_->setSkeletonLayout(layout_by_name(playback_->layout));
        timeline_->setFrameCount(static_cast<int>(playback_->generated.size()), 30.0);
        std::vector<TimelineMarker> markers;
        if (playback_->true_contact >= 0)
          markers.push_back({playback_->true_contact, QColor(214, 39, 40), tr("contact (real)")});
        if (playback_->generated_contact >= 0)
          markers.push_back(
              {playback_->generated_contact, QColor(148, 103, 189), tr("contact (generated)")});
        timeline_->setMarkers(markers);
        playback_info_->setText(tr("%1: contact frame real %2, generated %3")
                                    .arg(QString::fromStdString(playback_->take_key))
                                    .arg(playback_->true_contact)
                                    .arg(playback_->generated_contact));
        const int frame = std::max(0, playback_->true_contact);
        timeline_->setFrame(frame);
        showFrame(timeline_->frame());
        emit playbackReady();
      });
}

void TrainPage::showFrame(int frame) {
  if (!playback_ || frame < 0 || frame >= static_cast<int>(playback_->generated.size())) return;
  view_->setPersons(playback_->input[frame], playback_->target[frame]);
  view_->setSecondaryPersons(Pose{}, playback_->generated[frame]);
}

int TrainPage::playbackFrames() const {
  return playback_ ? static_cast<int>(playback_->generated.size()) : 0;
}

void TrainPage::deleteSplit() {
  if (!document_ || split_->currentIndex() < 0 || split_task_->running() || training() ||
      crossvalRunning())
    return;
  const QString name = split_->currentData().toString();
  QMessageBox ask(QMessageBox::Question, tr("Delete split"),
                  tr("Delete the split '%1'? Its takes stay in the study; only the split is "
                     "removed. A split that training runs use is kept.")
                      .arg(name),
                  QMessageBox::Yes | QMessageBox::Cancel, this);
  ask.setObjectName(QStringLiteral("deleteSplitQuestion"));
  ask.setDefaultButton(QMessageBox::Cancel);
  if (ask.exec() != QMessageBox::Yes) return;
  const auto path = document_->path();
  const std::string split = name.toStdString();
  // The write goes through the worker's own connection, as every study write of the studio.
  split_task_->start([path, split](TaskContext&) {
    Study study = Study::open(path);
    study.delete_split(split);
  });
  setIdle(!training());
}

}  // namespace pairlab::studio
