#include "app/studio/clips_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QInputDialog>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QTimer>
#include <algorithm>
#include <set>

#include "annotate/review.h"
#include "annotate/suggest.h"
#include "app/studio/background_task.h"
#include "app/studio/distance_plot.h"
#include "app/studio/draft_keeper.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_document.h"
#include "app/studio/study_writer.h"
#include "app/studio/timeline.h"

namespace pairlab::studio {

QString ClipsPage::frameText(const std::optional<int>& frame) {
  return frame ? QString::number(*frame) : QString("-");
}

struct ClipsPage::LoadedRows {
  std::vector<Row> rows;
  std::vector<KeptDraft> kept;
};

struct ClipsPage::LoadedTake {
  Id take_id = 0;
  std::vector<Frame> frames;
  std::vector<double> distance_m;
  std::optional<int> suggested_contact;
};

void ClipsPage::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  // Drafts not saved nor discarded stay in the file (a window closed without asking, a test):
  // the keeper writes what is pending before it goes, and they are offered on the next open.
  keeper_.reset();
  writer_.reset();
  document_ = document;
  ++document_generation_;
  workspace_ = annotate::ClipReviewWorkspace(rememberedAnnotator().toStdString());
  keep_state_->hide();
  if (document_) {
    keeper_ = std::make_unique<DraftKeeper>(document_->path());
    writer_ = std::make_unique<StudyWriter>(document_->path());
    connect(keeper_.get(), &DraftKeeper::failed, this, [this](const QString& message) {
      keep_state_->setText(tr("Unsaved edits are not kept in the study file: %1").arg(message));
      keep_state_->show();
    });
    connect(keeper_.get(), &DraftKeeper::kept, keep_state_, &QLabel::hide);
  }
  updateAnnotatorLabel();
  wanted_take_ = attempted_take_ = shown_take_ = 0;
  frames_.clear();
  suggested_contact_.reset();
  view_->clear();
  timeline_->setFrameCount(0, 30.0);
  plot_->setDistances({});
  info_->setText(document_ ? tr("Select a take.") : tr("No study open."));
  if (document_) {
    document_->setAnnotator(me());
    connect(document_, &StudyDocument::takesChanged, this, &ClipsPage::loadRows);
    view_->setFloorY(-document_->snapshot().info.sensor_height_m);
  }
  fillTable();
  showDraft();
  if (document_) loadRows();
}

void ClipsPage::loadRows() {
  if (!document_) return;
  // A take recorded meanwhile (its frame count, its status) must not stay as it was listed.
  if (row_loader_->running()) {
    rows_again_ = true;
    return;
  }
  rows_again_ = false;
  const auto path = document_->path();
  std::vector<Take> takes = document_->snapshot().takes;
  std::map<Id, std::string> codes;
  for (const auto& p : document_->snapshot().participants) codes[p.id] = p.code;
  row_loader_->run<LoadedRows>(
      [path, takes, codes](TaskContext&) {
        const Study study = Study::open(path);
        LoadedRows loaded;
        loaded.kept = study.kept_drafts();
        loaded.rows = annotate::read_clip_rows(study, takes, codes);
        return loaded;
      },
      [this](LoadedRows loaded) {
        if (rows_again_) return;  // stale: the next read follows
        workspace_.set_rows(std::move(loaded.rows), std::move(loaded.kept));
        fillTable();
        reloadShownIfStale();
        emit rowsLoaded();
        // After this callback has returned: the offer is a modal box.
        const unsigned generation = document_generation_;
        QTimer::singleShot(0, this, [this, generation] { offerKeptDrafts(generation); });
      });
}

void ClipsPage::reloadShownIfStale() {
  // The page reads the first clip as soon as takes are listed, also while that take is still
  // being recorded (0 frames, no suggestion): once the list says the take has more frames, or a
  // suggestion was stored since (Study > Suggest contacts), the shown clip is read again.
  const Row* row = workspace_.row(shown_take_);
  if (!row || wanted_take_ != shown_take_ || loader_->running()) return;
  const auto stored = row->current.find(kSuggestionAnnotator);
  const bool new_frames = row->take.frame_count != static_cast<int>(frames_.size());
  const bool new_suggestion =
      stored != row->current.end() && stored->second.contact_frame != suggested_contact_;
  if (!new_frames && !new_suggestion) return;
  attempted_take_ = 0;
  startLoad();
}

void ClipsPage::publishUnsaved() {
  if (!document_) return;
  const std::vector<Id> takes = workspace_.unsaved_takes();
  document_->setUnsavedTakes(std::set<Id>(takes.begin(), takes.end()));
}

void ClipsPage::fillTable() {
  const Id keep = shown_take_;
  {
    // The list's reset must not read as the user choosing another clip.
    const QSignalBlocker block(table_->selectionModel());
    model_->reset();
  }
  // Participants and annotators of the filters follow the study.
  const QVariant keep_participant = participant_->currentData();
  const QVariant keep_annotator = annotator_->currentData();
  {
    const QSignalBlocker b1(participant_);
    const QSignalBlocker b2(annotator_);
    while (participant_->count() > 1) participant_->removeItem(1);
    while (annotator_->count() > 1) annotator_->removeItem(1);
    if (document_) {
      for (const auto& p : document_->snapshot().participants)
        participant_->addItem(QString::fromStdString(p.code), QVariant::fromValue(p.id));
    }
    for (const auto& name : workspace_.annotators())
      annotator_->addItem(QString::fromStdString(name), QString::fromStdString(name));
    participant_->setCurrentIndex(std::max(0, participant_->findData(keep_participant)));
    annotator_->setCurrentIndex(std::max(0, annotator_->findData(keep_annotator)));
  }
  applyFilter();
  table_->resizeColumnsToContents();
  if (keep != 0) {
    keepCurrent(keep);
  } else if (visibleRows() > 0) {
    for (int r = 0; r < model_->rowCount(); ++r) {
      if (!table_->isRowHidden(r)) {
        table_->selectRow(r);
        break;
      }
    }
  }
}

void ClipsPage::applyFilter() {
  annotate::ClipFilter filter;
  if (const QVariant v = participant_->currentData(); v.isValid())
    filter.participant = v.toLongLong();
  if (const QVariant v = hands_->currentData(); v.isValid())
    filter.hands = v.toString().toStdString();
  if (const QVariant v = height_->currentData(); v.isValid())
    filter.height = v.toString().toStdString();
  if (const QVariant v = status_->currentData(); v.isValid())
    filter.status = v.toString().toStdString();
  if (const QVariant v = flag_->currentData(); v.isValid()) filter.flags = v.toUInt();
  if (const QVariant v = annotator_->currentData(); v.isValid())
    filter.annotator = v.toString().toStdString();
  filter.disagreement_only = disagreement_->isChecked();
  filter.show_interrupted = interrupted_->isChecked();
  const auto& rows = workspace_.rows();
  for (int r = 0; r < model_->rowCount() && r < static_cast<int>(rows.size()); ++r)
    table_->setRowHidden(r, !workspace_.visible(rows[r], filter));
  const int interrupted = workspace_.interrupted_takes();
  interrupted_->setText(interrupted_->isChecked()
                            ? tr("show interrupted takes (%1 shown)").arg(interrupted)
                            : tr("show interrupted takes (%1 hidden)").arg(interrupted));
  count_->setText(tr("%1 of %2 takes").arg(visibleRows()).arg(rows.size()));
}

int ClipsPage::visibleRows() const {
  int n = 0;
  for (int r = 0; r < model_->rowCount(); ++r) n += table_->isRowHidden(r) ? 0 : 1;
  return n;
}

bool ClipsPage::selectTake(Id take_id) {
  if (const int r = model_->rowOf(take_id); r >= 0) {
    if (table_->isRowHidden(r)) {
      for (QComboBox* b : {participant_, hands_, height_, status_, flag_, annotator_})
        b->setCurrentIndex(0);
      disagreement_->setChecked(false);
      if (workspace_.row(take_id)->take.status == TakeStatus::Interrupted)
        interrupted_->setChecked(true);
    }
    table_->selectRow(r);
    table_->setCurrentIndex(model_->index(r, 0));
    return true;
  }
  return false;
}

void ClipsPage::keepCurrent(Id take_id) {
  const int r = model_->rowOf(take_id);
  if (r < 0) return;
  if (!table_->isRowHidden(r)) {
    table_->selectRow(r);
    table_->setCurrentIndex(model_->index(r, 0));
    return;
  }
  // The edit took the clip out of the filtered list (annotated, settled): the filters stay,
  // the clip stays shown, and Down goes on to the next one in the list.
  const QSignalBlocker block(table_->selectionModel());
  table_->clearSelection();
  table_->selectionModel()->setCurrentIndex(model_->index(r, 0), QItemSelectionModel::NoUpdate);
}

bool ClipsPage::loading() const {
  return loader_->running() || row_loader_->running() || rows_again_;
}

void ClipsPage::onCurrentRowChanged() {
  const Id take = model_->takeAt(table_->currentIndex().row());
  if (take == 0) return;
  wanted_take_ = take;
  if (!loader_->running() && wanted_take_ != shown_take_) startLoad();
}

void ClipsPage::startLoad() {
  if (!document_ || wanted_take_ == 0) return;
  const Id take_id = wanted_take_;
  attempted_take_ = take_id;
  const auto path = document_->path();
  const Row* row = workspace_.row(take_id);
  const std::string layout = row ? row->take.layout : "kinect_v2";
  const std::optional<HandCombination> planned =
      row ? row->take.hands : std::optional<HandCombination>{};
  loader_->run<LoadedTake>(
      [path, take_id, layout, planned](TaskContext&) {
        const Study study = Study::open(path);
        LoadedTake loaded;
        loaded.take_id = take_id;
        loaded.frames = study.frames(take_id);
        // The plot shows the suggestion's cleaned distance; computing it here keeps the GUI free.
        const auto s = annotate::suggest(layout_by_name(layout), loaded.frames, {}, planned);
        loaded.distance_m = s.distance_m;
        if (auto stored = study.current_annotation(take_id, kSuggestionAnnotator)) {
          loaded.suggested_contact = stored->contact_frame;
        } else if (s.contact) {
          loaded.suggested_contact = s.contact->frame;
        }
        return loaded;
      },
      [this](LoadedTake loaded) {
        if (!document_ || loaded.take_id != wanted_take_) return;
        const Row* row = workspace_.row(loaded.take_id);
        if (!row) return;
        shown_take_ = loaded.take_id;
        frames_ = std::move(loaded.frames);
        suggested_contact_ = loaded.suggested_contact;
        view_->setSkeletonLayout(layout_by_name(row->take.layout));
        timeline_->setFrameCount(static_cast<int>(frames_.size()), row->take.fps);
        plot_->setDistances(std::move(loaded.distance_m));
        plot_->setSuggestedContact(suggested_contact_);
        ensureShownDraft();
        info_->setText(
            tr("%1   %2   %3 frames")
                .arg(QString::fromStdString(row->take.key), QString::fromStdString(row->persons))
                .arg(frames_.size()));
        // Open where the work is: the draft's contact (the annotator's own, else the
        // suggestion's), else the suggested contact, else the first frame.
        const auto* d = draft();
        const int open_at = d && d->annotation().contact_frame ? *d->annotation().contact_frame
                                                               : suggested_contact_.value_or(0);
        timeline_->setFrame(
            std::clamp(open_at, 0, std::max(0, static_cast<int>(frames_.size()) - 1)));
        showFrame(timeline_->frame());
        showDraft();
        emit takeShown(shown_take_);
      });
}

void ClipsPage::showFrame(int frame) {
  if (frame < 0 || frame >= static_cast<int>(frames_.size())) return;
  view_->setPersons(frames_[frame].a, frames_[frame].b);
  plot_->setCurrentFrame(frame);
}

const annotate::AnnotationDraft* ClipsPage::draft() const {
  return draftOf(shown_take_);
}

const annotate::AnnotationDraft* ClipsPage::draftOf(Id take_id) const {
  return workspace_.draft(take_id);
}

bool ClipsPage::hasUnsavedDraft(Id take_id) const {
  return workspace_.has_unsaved(take_id);
}

int ClipsPage::unsavedDrafts() const {
  return static_cast<int>(workspace_.unsaved_takes().size());
}

QString ClipsPage::takeKey(Id take_id) const {
  const Row* row = workspace_.row(take_id);
  return row ? QString::fromStdString(row->take.key) : QString::number(take_id);
}

void ClipsPage::ensureShownDraft() {
  workspace_.ensure_draft(shown_take_);
}

annotate::AnnotationDraft* ClipsPage::editableDraft() {
  if (!workspace_.draft(shown_take_)) return nullptr;
  if (workspace_.annotator().empty()) {
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Annotator"), tr("Your name:"),
                                               QLineEdit::Normal, QString(), &ok)
                             .trimmed();
    if (!ok || name.isEmpty()) return nullptr;
    // Nothing can be unsaved without a name, so this asks nothing: every draft starts again
    // from this annotator's saved version, and the edit applies to that.
    if (!switchAnnotator(name)) return nullptr;
  }
  return workspace_.editable_draft(shown_take_);
}

bool ClipsPage::refuseWhileWriting() {
  if (!writer_ || !writer_->busy()) return false;
  edit_state_->setText(tr("Still saving to the study (it is busy); try again in a moment."));
  return true;
}

void ClipsPage::edit(const std::function<void(annotate::AnnotationDraft&)>& change) {
  if (refuseWhileWriting()) return;
  if (auto* d = editableDraft()) {
    change(*d);
    draftChanged(shown_take_);
  }
  showDraft();
}

void ClipsPage::draftChanged(Id take_id) {
  const auto* d = draftOf(take_id);
  if (d && keeper_ && !workspace_.annotator().empty()) {
    keeper_->keep(take_id, workspace_.annotator(),
                  d->dirty() ? std::optional<KeptDraft>(d->kept()) : std::nullopt);
  }
  updateMarker(take_id);
  publishUnsaved();
}

void ClipsPage::updateMarker(Id take_id) {
  model_->takeChanged(take_id);
}

void ClipsPage::updateAnnotatorLabel() {
  me_label_->setText(me().isEmpty() ? tr("Annotator: (asked at the first edit)")
                                    : tr("Annotator: %1").arg(me()));
}

void ClipsPage::askAnnotatorName() {
  bool ok = false;
  const QString name =
      QInputDialog::getText(this, tr("Annotator"), tr("Your name:"), QLineEdit::Normal, me(), &ok)
          .trimmed();
  if (ok && !name.isEmpty()) switchAnnotator(name);
}

bool ClipsPage::switchAnnotator(const QString& name) {
  if (name == me()) return true;
  if (refuseWhileWriting()) return false;
  if (!maybeSave()) return false;
  workspace_.switch_annotator(name.toStdString());
  setRememberedAnnotator(name);
  if (document_) document_->setAnnotator(name);
  updateAnnotatorLabel();
  ensureShownDraft();
  fillTable();
  showDraft();
  // Reads this annotator's kept drafts again and offers them.
  loadRows();
  return true;
}

void ClipsPage::showDraft() {
  const auto* d = draft();
  const bool has = d != nullptr;
  for (QPushButton* b : hand_a_buttons_) b->setEnabled(has);
  for (QPushButton* b : hand_b_buttons_) b->setEnabled(has);
  for (QPushButton* b : flag_buttons_) b->setEnabled(has);
  for (QPushButton* b : {accept_, reject_}) b->setEnabled(has);
  adjudicate_->setEnabled(workspace_.can_adjudicate(shown_take_));
  undo_->setEnabled(has && d->can_undo());
  redo_->setEnabled(has && d->can_redo());
  save_->setEnabled(has && d->dirty());
  hands_warning_->hide();
  if (!has) {
    edit_state_->clear();
    plot_->setContact(std::nullopt);
    plot_->setTrim(std::nullopt, std::nullopt);
    return;
  }
  const Annotation& a = d->annotation();
  if (const auto differ = workspace_.hands_warning(shown_take_)) {
    hands_warning_->setText(
        tr("⚠ Hands %1: check the hands, or the take was performed otherwise than planned.")
            .arg(QString::fromStdString(*differ)));
    hands_warning_->show();
  }
  const Hand hands[] = {Hand::Left, Hand::Right, Hand::Both};
  for (int i = 0; i < 3; ++i) {
    hand_a_buttons_[i]->setChecked(a.hand_a == hands[i]);
    hand_b_buttons_[i]->setChecked(a.hand_b == hands[i]);
  }
  const unsigned bits[] = {kFlagTrackingGlitch, kFlagOcclusion, kFlagPersonsSwapped,
                           kFlagIncomplete, kFlagOther};
  for (int i = 0; i < 5; ++i) flag_buttons_[i]->setChecked((a.flags & bits[i]) != 0);
  accept_->setChecked(a.accepted == true);
  reject_->setChecked(a.accepted == false);
  plot_->setContact(a.contact_frame);
  plot_->setTrim(a.trim_start, a.trim_end);
  std::vector<TimelineMarker> markers;
  if (suggested_contact_)
    markers.push_back({*suggested_contact_, QColor(120, 120, 120), tr("contact (suggested)")});
  if (a.contact_frame) markers.push_back({*a.contact_frame, QColor(214, 39, 40), tr("contact")});
  if (a.trim_start) markers.push_back({*a.trim_start, QColor(44, 160, 44), tr("trim start")});
  if (a.trim_end) markers.push_back({*a.trim_end, QColor(44, 160, 44), tr("trim end")});
  timeline_->setMarkers(markers);
  const QString who = a.annotator.empty() ? tr("(name asked at the first edit)")
                                          : QString::fromStdString(a.annotator);
  edit_state_->setText(tr("%1: contact %2, hands %3%4, trim %5:%6%7")
                           .arg(who, frameText(a.contact_frame),
                                a.hand_a ? QString(hand_code(*a.hand_a)) : QString("-"),
                                a.hand_b ? QString(hand_code(*a.hand_b)) : QString("-"),
                                frameText(a.trim_start), frameText(a.trim_end),
                                d->dirty() ? tr("  (not saved)") : QString()));
}

}  // namespace pairlab::studio
