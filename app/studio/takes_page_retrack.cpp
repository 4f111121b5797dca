// The Takes page's versions of a take's frames and its Retrack…: the version box, the job with
// its progress and Cancel, and the line that says what the retrack did (the library's own text,
// capture::mark_gone_recordings and capture::retrack_report, as `pairlab retrack` prints it).
#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStringList>
#include <QVBoxLayout>

#include "app/studio/background_task.h"
#include "app/studio/study_document.h"
#include "app/studio/study_writer.h"
#include "app/studio/take_model.h"
#include "app/studio/takes_page.h"
#include "capture/retrack.h"

namespace pairlab::studio {
namespace {

// "v2 retracked by pairlab, 2026-12-24T08:10:00Z": which tracker, when.
QString versionText(const FrameVersion& v) {
  const QString tracker =
      v.tracker.empty() ? QObject::tr("an unknown tracker") : QString::fromStdString(v.tracker);
  const QString made_at = QString::fromStdString(v.made_at);
  // QString::arg fills the lowest placeholder first: all three in one call.
  return v.version == 1 ? QObject::tr("v1 recorded with %1, %2").arg(tracker, made_at)
                        : QObject::tr("v%1 retracked by %2, %3")
                              .arg(QString::number(v.version), tracker, made_at);
}

}  // namespace

// What a retrack said, written by its worker and read on the GUI thread once the job ended.
struct TakesPage::RetrackSaid {
  std::filesystem::path study;
  Id take_id = 0;
  std::vector<std::string> lines;
  bool stored = false;  // its version is in the study, even when Cancel came too late
};

QLayout* TakesPage::buildVersionsRow() {
  versions_ = new QComboBox(this);
  versions_->setObjectName(QStringLiteral("frameVersions"));
  versions_->setToolTip(
      tr("The version of its frames the take reads: as recorded, or tracked "
         "again from its recorded depth"));
  versions_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
  versions_->setMinimumContentsLength(24);
  retrack_ = new QPushButton(tr("Retrack…"), this);
  retrack_->setObjectName(QStringLiteral("retrack"));
  retrack_->setFocusPolicy(Qt::NoFocus);
  cancel_retrack_ = new QPushButton(tr("Cancel"), this);
  cancel_retrack_->setObjectName(QStringLiteral("cancelRetrack"));
  cancel_retrack_->setFocusPolicy(Qt::NoFocus);
  cancel_retrack_->hide();
  retrack_progress_ = new QProgressBar(this);
  retrack_progress_->setRange(0, 1000);
  retrack_progress_->hide();
  retrack_result_ = new QLabel(this);
  retrack_result_->setObjectName(QStringLiteral("retrackResult"));
  retrack_result_->setTextFormat(Qt::PlainText);  // take keys and paths are shown as they are
  retrack_result_->setWordWrap(true);
  retrack_result_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  retrack_result_->hide();
  retracker_ = new BackgroundTask(this);
  versions_loader_ = new BackgroundTask(this);
  connect(versions_loader_, &BackgroundTask::finished, this, [this] {
    if (versions_stale_) refreshShownVersions();
  });

  connect(versions_, &QComboBox::activated, this,
          [this](int index) { useFrameVersion(versions_->itemData(index).toInt()); });
  connect(retrack_, &QPushButton::clicked, this, &TakesPage::retrackShownTake);
  connect(cancel_retrack_, &QPushButton::clicked, retracker_, &BackgroundTask::cancel);
  connect(retracker_, &BackgroundTask::progress, this, [this](double fraction, const QString&) {
    retrack_progress_->setValue(static_cast<int>(fraction * 1000));
  });
  connect(retracker_, &BackgroundTask::failed, this, [this](const QString& message) {
    retrackDone(message);
    showError(this, tr("Take not retracked"), message);
  });
  connect(retracker_, &BackgroundTask::cancelled, this, [this] { retrackDone({}); });
  connect(retracker_, &BackgroundTask::succeeded, this, [this] { retrackDone({}); });
  connect(retracker_, &BackgroundTask::finished, this, [this] {
    retrack_progress_->hide();
    cancel_retrack_->hide();
    retrack_->show();
  });

  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Frames"), this));
  row->addWidget(versions_, 1);
  row->addWidget(retrack_);
  row->addWidget(retrack_progress_);
  row->addWidget(cancel_retrack_);
  auto* rows = new QVBoxLayout;
  rows->addLayout(row);
  rows->addWidget(retrack_result_);
  return rows;
}

void TakesPage::showVersions(std::vector<FrameVersion> versions, const Take& take) {
  versions_shown_ = std::move(versions);
  const QSignalBlocker block(versions_);
  versions_->clear();
  for (const FrameVersion& v : versions_shown_) {
    versions_->addItem(versionText(v), v.version);
    versions_->setItemData(versions_->count() - 1, QString::fromStdString(v.tracker_detail),
                           Qt::ToolTipRole);
    if (v.in_use) versions_->setCurrentIndex(versions_->count() - 1);
  }
  versions_->setEnabled(versions_shown_.size() > 1);
  retrack_->setEnabled(!take.oni_path.empty() && take.status != TakeStatus::Recording &&
                       !retracker_->running());
  retrack_->setToolTip(take.oni_path.empty()
                           ? tr("This take was recorded without its depth: nothing to retrack")
                           : tr("Track the take's recorded depth (%1) again with PairLab's "
                                "tracker, into a new version of its frames")
                                 .arg(QString::fromStdString(take.oni_path)));
}

bool TakesPage::useFrameVersion(int version) {
  if (!document_ || !writer_ || shown_take_ == 0) return false;
  clearRetrackResult();
  const Id take_id = shown_take_;
  bool used = false;
  try {
    writer_->write([take_id, version](Study& study) { study.use_frame_version(take_id, version); });
    used = true;
  } catch (const std::exception& e) {
    showError(this, tr("Frames not switched"), QString::fromUtf8(e.what()));
  }
  try {
    document_->reloadTakes();
  } catch (const std::exception& e) {
    showError(this, tr("Takes not read"), QString::fromUtf8(e.what()));
  }
  // The same take, its other frames: load it again whatever the snapshot did.
  shown_take_ = 0;
  requestTake(take_id);
  return used;
}

void TakesPage::refreshShownVersions() {
  if (!document_ || shown_take_ == 0) return;
  if (versions_loader_->running()) {
    versions_stale_ = true;  // read again once this reading ends
    return;
  }
  versions_stale_ = false;
  const Id take_id = shown_take_;
  const auto path = document_->path();
  versions_loader_->run<std::vector<FrameVersion>>(
      [path, take_id](TaskContext&) {
        return Study::open(path, StudyAccess::ReadOnly).frame_versions(take_id);
      },
      [this, path, take_id](std::vector<FrameVersion> versions) {
        if (!document_ || document_->path() != path || take_id != shown_take_) return;
        const auto in_use = [](const std::vector<FrameVersion>& list) {
          for (const FrameVersion& v : list)
            if (v.in_use) return v.version;
          return 0;
        };
        const bool same_list = versions.size() == versions_shown_.size() &&
                               in_use(versions) == in_use(versions_shown_);
        if (same_list) return;
        if (in_use(versions) != in_use(versions_shown_)) {
          shown_take_ = 0;  // other frames are in use: the take's frames load again
          requestTake(take_id);
          return;
        }
        for (const Take& t : takes_->takes()) {
          if (t.id == take_id) showVersions(std::move(versions), t);
        }
      });
}

bool TakesPage::retracking() const {
  return retracker_->running();
}

QString TakesPage::retrackResultText() const {
  return retrack_result_->text();
}

void TakesPage::clearRetrackResult() {
  // What the job under way says comes when it ends (unless the study changed meanwhile).
  if (retracker_->running() && document_ && retrack_said_ &&
      retrack_said_->study == document_->path())
    return;
  retrack_said_take_ = 0;
  retrack_result_->clear();
  retrack_result_->hide();
}

void TakesPage::retrackShownTake() {
  if (!document_ || shown_take_ == 0 || retracker_->running()) return;
  clearRetrackResult();
  const Id take_id = shown_take_;
  const auto path = document_->path();
  auto said = std::make_shared<RetrackSaid>();
  said->study = path;
  said->take_id = take_id;
  retrack_said_ = said;
  retrack_->hide();
  retrack_progress_->setValue(0);
  retrack_progress_->show();
  cancel_retrack_->show();
  retracker_->start([path, take_id, said](TaskContext& ctx) {
    said->lines = capture::mark_gone_recordings(path);
    capture::RetrackOptions options;
    options.progress = [&ctx](int done, int total) {
      ctx.report(total > 0 ? static_cast<double>(done) / total : 0.0);
      return !ctx.cancelled();
    };
    try {
      const capture::RetrackResult result = capture::retrack_take(path, take_id, options);
      said->stored = true;
      for (const std::string& line : capture::retrack_report(result)) said->lines.push_back(line);
    } catch (const capture::RetrackCancelled& e) {
      said->lines.emplace_back(e.what());  // ctx is cancelled: the task says so, not failed
    }
  });
}

void TakesPage::retrackDone(const QString& failure) {
  const std::shared_ptr<RetrackSaid> said = std::move(retrack_said_);
  if (!said) return;
  if (!document_ || document_->path() != said->study) {
    emit retrackEnded(said->stored);  // the study it retracked in is no longer open
    return;
  }
  QStringList lines;
  for (const std::string& line : said->lines) lines << QString::fromStdString(line);
  if (!failure.isEmpty()) lines << failure;
  retrack_said_take_ = said->take_id;
  retrack_result_->setText(lines.join(QLatin1Char('\n')));
  retrack_result_->setVisible(!lines.isEmpty());
  // Marked takes and a new version change the list and the take's versions.
  if (document_ && (said->stored || !said->lines.empty())) {
    try {
      document_->reloadTakes();
    } catch (const std::exception& e) {
      showError(this, tr("Takes not read"), QString::fromUtf8(e.what()));
    }
  }
  if (said->stored && shown_take_ == said->take_id) {
    shown_take_ = 0;
    requestTake(said->take_id);
  }
  emit retrackEnded(said->stored);
}

}  // namespace pairlab::studio
