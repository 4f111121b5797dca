// The Train page: choose a split, a method and its hyper-parameters, train on a worker thread
// with live loss curves, cancel (the best model so far is kept), the table 1 results of the
// study's runs, and the paper's figure 7: a test take with the real and the generated partner.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "annotate/label_policy.h"
#include "app/studio/page.h"
#include "trainer/method.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QFormLayout;
class QLineEdit;
class QScrollArea;
class QSpinBox;
class QTabWidget;
class QTableView;
class QToolButton;

namespace pairlab::trainer {
class TrainWorkspace;
}

namespace pairlab::studio {

class BackgroundTask;
class HyperForm;
class LearningCurveView;
class LossChart;
class ResultsModel;
class SkeletonView;
class StudyDocument;
class Timeline;
struct LiveRun;
struct Playback;

class TrainPage : public Page {
  Q_OBJECT
 public:
  explicit TrainPage(QWidget* parent = nullptr);
  ~TrainPage() override;
  void setDocument(StudyDocument* document) override;

  // The hyper-parameters the form holds for the chosen method.
  trainer::HyperParameters hyperParameters() const;
  annotate::LabelPolicy labelPolicy() const;
  bool training() const;
  int playbackFrames() const;  // frames of the shown take, 0 when none

  // Reads the study's splits again (one was made from the Study menu), keeping the chosen one.
  void reloadSplits();
  // Splits, runs and the results again (another program trained or split); a run training
  // here keeps its form and results until it ends.
  void reloadStudy();

  // For tests and the screenshot tool.
  QComboBox* splitBox() const { return split_; }
  // Deletes the chosen split after a question; refused (with the runs named) while runs use it.
  QToolButton* deleteSplitButton() const { return delete_split_; }
  QScrollArea* formScroll() const { return form_scroll_; }
  QFormLayout* formLayout() const { return form_; }
  QComboBox* methodBox() const { return method_; }
  // The label policy (annotate/label_policy.h codes as item data) and what it leaves out of
  // the chosen split's training takes, counted off the GUI thread before Start.
  QComboBox* labelsBox() const { return labels_; }
  QLabel* censusLabel() const { return census_; }
  // The hyper-parameter form's widget of a schema entry (train_page_form.h), nullptr for none.
  QWidget* fieldWidget(const std::string& name) const;
  QSpinBox* hiddenBox() const;
  QSpinBox* epochsBox() const;
  QSpinBox* batchBox() const;
  QSpinBox* patienceBox() const;
  QPushButton* startButton() const { return start_; }
  QPushButton* cancelButton() const { return cancel_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* statusLabel() const { return status_; }
  LossChart* chart() const { return chart_; }
  LearningCurveView* learningCurve() const { return learning_curve_; }
  // Table 1: a view over the workspace's rows (results_model.h).
  QTableView* results() const { return results_; }
  QComboBox* runBox() const { return run_; }
  QComboBox* takeBox() const { return take_; }
  QPushButton* showButton() const { return show_; }
  SkeletonView* view() const { return view_; }
  Timeline* timeline() const { return timeline_; }
  QLabel* legend() const { return legend_; }
  QTabWidget* tabs() const { return tabs_; }
  // Whether the form shows the row of this field (it follows the method: the shared entries
  // and the method's own, e.g. the window and PCA sizes for the conventional method alone).
  bool fieldShown(QWidget* field) const;
  QSpinBox* layersBox() const;
  QSpinBox* vogtWindowBox() const;
  QDoubleSpinBox* weightAbsBox() const;
  QDoubleSpinBox* seedBox() const;  // a seed goes to 4294967295, past a QSpinBox
  // What the page holds beyond its widgets: the method, its values, table 1, the run picked.
  const trainer::TrainWorkspace& workspace() const { return *workspace_; }
  // A model file to start from (pairlab pretrain's, or any of the same method and layout);
  // empty: random weights.
  QLineEdit* initFromEdit() const { return init_from_; }

  // Cross-validation (trainer::run_crossval, as `pairlab crossval`), on the learning-curve tab:
  // the folds, training sizes, methods and augmentation asked for; every method with its
  // defaults and the form's epochs, patience and seed, the form's method with all of the form.
  QWidget* crossvalTab() const { return crossval_tab_; }
  QSpinBox* crossvalFoldsBox() const { return cv_folds_; }
  QLineEdit* crossvalSizesEdit() const { return cv_sizes_; }
  QComboBox* crossvalAugmentBox() const { return cv_augment_; }
  QCheckBox* crossvalMethodBox(trainer::Method method) const;
  QPushButton* crossvalStartButton() const { return cv_start_; }
  QPushButton* crossvalCancelButton() const { return cv_cancel_; }
  QProgressBar* crossvalProgressBar() const { return cv_progress_; }
  QLabel* crossvalStatusLabel() const { return cv_status_; }
  bool crossvalRunning() const;
  // The ETA text for an epoch report: "under 1 s" rather than "0 s" while epochs remain.
  static QString etaText(double eta_s, int epoch, int epochs);

 public slots:
  void start();
  void cancel();
  void startCrossval();
  void cancelCrossval();
  void deleteSplit();
  void showPlayback();

 signals:
  void runFinished();       // the table and the run list are refreshed
  void censusReady();       // censusLabel() shows the counts for the current choice
  void playbackReady();     // the generated partner is on the view
  void curveShown();        // the chart shows the chosen stored run's curve
  void crossvalFinished();  // ended (done, cancelled or failed); the learning curve is re-read
  void splitDeleted();      // the split list is read again

 private:
  void fillSplits();
  void fillLabels();
  void countLabels();
  void fillRuns();
  void fillTakes();
  void refreshResults();
  void applyDefaults();
  void followMethod();
  void showStoredCurve();
  void onProgress();
  void showFrame(int frame);
  void setIdle(bool idle);
  // The form's refusal of a value or of a start, in the status line (it names the field).
  void showRefusal(const QString& message);

  StudyDocument* document_ = nullptr;
  QComboBox* split_;
  QToolButton* delete_split_;
  QScrollArea* form_scroll_ = nullptr;
  QComboBox* method_;
  QComboBox* labels_;
  QLabel* census_;
  std::unique_ptr<trainer::TrainWorkspace> workspace_;
  QLineEdit* init_from_;
  QFormLayout* form_ = nullptr;
  std::unique_ptr<HyperForm> hyper_form_;
  QLabel* legend_;
  QTabWidget* tabs_;
  QPushButton* start_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  LossChart* chart_;
  LearningCurveView* learning_curve_;
  QTableView* results_;
  ResultsModel* results_model_;
  QComboBox* run_;
  QComboBox* take_;
  QPushButton* show_;
  QLabel* playback_info_;
  SkeletonView* view_;
  Timeline* timeline_;
  BackgroundTask* train_task_;
  BackgroundTask* play_task_;
  BackgroundTask* census_task_;
  BackgroundTask* split_task_;
  BackgroundTask* crossval_task_;
  QWidget* crossval_tab_;
  QSpinBox* cv_folds_;
  QLineEdit* cv_sizes_;
  QComboBox* cv_augment_;
  std::vector<std::pair<trainer::Method, QCheckBox*>> cv_methods_;
  QPushButton* cv_start_;
  QPushButton* cv_cancel_;
  QProgressBar* cv_progress_;
  QLabel* cv_status_;
  bool census_again_ = false;  // the choice changed while a count ran
  std::shared_ptr<LiveRun> live_;
  std::unique_ptr<Playback> playback_;
  std::size_t shown_epochs_ = 0;
};

}  // namespace pairlab::studio
