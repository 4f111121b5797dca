// The Clips page: what the page writes to the study, each write on the StudyWriter: saving a draft
// (and the conflict with a version saved elsewhere meanwhile), adjudicating, discarding, and the
// drafts a crashed studio kept, offered back.
#include <QCheckBox>
#include <QDateTime>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QStringList>
#include <algorithm>

#include "annotate/records.h"
#include "app/studio/adjudication_dialog.h"
#include "app/studio/clips_page.h"
#include "app/studio/draft_keeper.h"
#include "app/studio/study_document.h"
#include "app/studio/study_writer.h"

namespace pairlab::studio {

// A save as the worker did it: the draft saved there, and the take's versions read back after.
struct ClipsPage::Written {
  std::optional<annotate::AnnotationDraft> draft;
  std::vector<Annotation> history;
};

namespace {

// What a version or draft says, for the boxes: "contact 64, hands L R, glitch, accepted".
QString annotationText(const Annotation& a) {
  QStringList parts;
  parts << QObject::tr("contact %1").arg(ClipsPage::frameText(a.contact_frame));
  parts << QObject::tr("hands %1 %2")
               .arg(a.hand_a ? QString(hand_code(*a.hand_a)) : QString("-"),
                    a.hand_b ? QString(hand_code(*a.hand_b)) : QString("-"));
  if (a.trim_start || a.trim_end)
    parts << QObject::tr("trim %1:%2")
                 .arg(ClipsPage::frameText(a.trim_start), ClipsPage::frameText(a.trim_end));
  if (a.flags) parts << QString::fromStdString(annotate::flags_text(a.flags));
  parts << (!a.accepted   ? QObject::tr("undecided")
            : *a.accepted ? QObject::tr("accepted")
                          : QObject::tr("rejected"));
  return parts.join(QStringLiteral(", "));
}

QString keyList(const QStringList& keys) {
  constexpr int kShown = 6;
  QString text = keys.mid(0, kShown).join(QStringLiteral(", "));
  if (keys.size() > kShown) text += QObject::tr(" and %1 more").arg(keys.size() - kShown);
  return text;
}

}  // namespace

bool ClipsPage::save() {
  // Without a name this asks it; the draft then starts from that annotator's version.
  if (!editableDraft()) return false;
  return saveTake(shown_take_);
}

bool ClipsPage::saveTake(Id take_id) {
  const annotate::AnnotationDraft* d = workspace_.draft(take_id);
  if (!d || !document_ || workspace_.annotator().empty()) return false;
  if (!d->dirty()) {
    // Saving an unchanged draft would only repeat (or, from the suggestion, invent) a version.
    if (take_id == shown_take_) edit_state_->setText(edit_state_->text() + tr("  (no changes)"));
    return true;
  }
  if (refuseWhileWriting()) return false;
  // The save discards the kept draft in its own transaction; a keep still on its way must
  // neither outrun it nor bring the draft back after it.
  keeper_->settleAnswering();
  keeper_->forget(take_id, workspace_.annotator());
  // The worker saves a copy; edits wait meanwhile (refuseWhileWriting), so the copy is the draft.
  std::optional<Written> written;
  try {
    written = writer_->write<Written>([draft = *d](Study& study) mutable {
      draft.save(study);
      std::vector<Annotation> history = study.annotation_history(draft.take().id);
      return Written{std::move(draft), std::move(history)};
    });
  } catch (const annotate::DraftConflict& conflict) {
    return resolveConflict(take_id, conflict);
  } catch (const std::exception& e) {
    draftChanged(take_id);
    showError(this, tr("Annotation not saved"), QString::fromUtf8(e.what()));
    return false;
  }
  workspace_.replace_draft(take_id, std::move(*written->draft));
  workspace_.set_history(take_id, written->history);
  fillTable();
  showDraft();
  publishUnsaved();
  document_->reloadReviews();
  emit saved(take_id);
  return true;
}

bool ClipsPage::resolveConflict(Id take_id, const annotate::DraftConflict& conflict) {
  annotate::AnnotationDraft& d = *workspace_.editable_draft(take_id);
  QMessageBox box(QMessageBox::Warning, tr("Saved elsewhere meanwhile"),
                  QString::fromUtf8(conflict.what()), QMessageBox::NoButton, this);
  box.setObjectName(QStringLiteral("draftConflictBox"));
  QString details = tr("Yours (not saved): %1").arg(annotationText(d.annotation()));
  if (conflict.current()) {
    details = tr("Saved: %1\n%2").arg(annotationText(*conflict.current()), details);
    box.addButton(QMessageBox::Save)->setText(tr("Save mine after it"));
    box.addButton(QMessageBox::Discard)->setText(tr("Use the saved one"));
  }
  box.setInformativeText(details);
  box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(QMessageBox::Cancel);
  const int answer = box.exec();
  if (answer == QMessageBox::Save && conflict.current()) {
    // The user has seen the other version; theirs stays in the history before this one.
    d.rebase(*conflict.current());
    return saveTake(take_id);
  }
  if (answer == QMessageBox::Discard && conflict.current()) {
    if (refuseWhileWriting()) return false;
    keeper_->settleAnswering();
    keeper_->forget(take_id, workspace_.annotator());
    std::vector<Annotation> history;
    try {
      history = writer_->write<std::vector<Annotation>>(
          [take_id, me = workspace_.annotator()](Study& study) {
            study.discard_draft(take_id, me);
            return study.annotation_history(take_id);
          });
    } catch (const std::exception& e) {
      showError(this, tr("Draft not discarded"), QString::fromUtf8(e.what()));
      return false;
    }
    workspace_.set_history(take_id, history);
    workspace_.restart_draft(take_id);
    fillTable();
    showDraft();
    return true;
  }
  // Cancel: the draft stays as it was, and kept.
  draftChanged(take_id);
  return false;
}

void ClipsPage::adjudicateShown() {
  const Row* row = workspace_.row(shown_take_);
  if (!row || !document_ || !adjudicate_->isEnabled()) return;
  const Id take_id = row->take.id;
  const QString key = QString::fromStdString(row->take.key);
  if (hasUnsavedDraft(take_id)) {
    // The adjudication becomes the adjudicator's current version; an unsaved draft of the same
    // take would then be based on a version that is no longer the current one.
    edit_state_->setText(tr("Save or undo your edits of %1 before adjudicating it.").arg(key));
    return;
  }
  constexpr int kAnyLength = 10000000;  // the take's length is not known yet
  AdjudicationDialog dialog(key, row->current,
                            row->take.frame_count > 0 ? row->take.frame_count : kAnyLength, me(),
                            this);
  if (dialog.exec() != QDialog::Accepted) return;
  const std::optional<Annotation> chosen = dialog.chosen();
  if (!chosen || refuseWhileWriting()) return;
  std::vector<Annotation> history;
  try {
    history = writer_->write<std::vector<Annotation>>(
        [chosen = *chosen, adjudicator = dialog.adjudicator().toStdString()](Study& study) {
          annotate::adjudicate(study, chosen, adjudicator);
          return study.annotation_history(chosen.take_id);
        });
  } catch (const std::exception& e) {
    showError(this, tr("Adjudication not saved"), QString::fromUtf8(e.what()));
    return;
  }
  workspace_.set_history(take_id, history);
  // The draft starts again from the version that now speaks for the take.
  workspace_.restart_draft(take_id);
  fillTable();
  showDraft();
  publishUnsaved();
  document_->reloadReviews();
  emit saved(take_id);
  // On the worklist ("disagreement only") the next disagreement comes up, as after Enter.
  if (disagreement_->isChecked()) nextClip();
}

bool ClipsPage::saveAll() {
  for (Id take : workspace_.unsaved_takes()) {
    if (!saveTake(take)) return false;
  }
  return true;
}

void ClipsPage::discardAll() {
  const std::vector<Id> takes = workspace_.unsaved_takes();
  const std::string who = workspace_.annotator();
  if (keeper_) keeper_->settleAnswering();
  for (Id take : takes) {
    if (keeper_) keeper_->forget(take, who);
  }
  if (document_ && !takes.empty()) {
    try {
      writer_->write([takes, who](Study& study) {
        study.transaction([&] {
          for (Id take : takes) study.discard_draft(take, who);
        });
      });
    } catch (const std::exception& e) {
      showError(this, tr("Drafts not discarded"), QString::fromUtf8(e.what()));
    }
  }
  workspace_.drop_unsaved();
  ensureShownDraft();
  fillTable();
  showDraft();
  publishUnsaved();
}

bool ClipsPage::maybeSave() {
  const std::vector<Id> takes = workspace_.unsaved_takes();
  if (takes.empty()) return true;
  // Closing now would ask about a draft whose save is still on its way.
  if (refuseWhileWriting()) return false;
  QStringList keys;
  for (Id take : takes) keys << takeKey(take);
  QMessageBox box(QMessageBox::Question, tr("Unsaved annotations"),
                  tr("Edits by %1 not saved yet in %2 %3: %4")
                      .arg(me())
                      .arg(takes.size())
                      .arg(takes.size() == 1 ? tr("take") : tr("takes"), keyList(keys)),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName(QStringLiteral("unsavedDraftsBox"));
  box.setInformativeText(tr("Save them as new versions, or discard the edits?"));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return saveAll();
    case QMessageBox::Discard:
      discardAll();
      return true;
    default:
      return false;
  }
}

void ClipsPage::offerKeptDrafts(unsigned generation) {
  if (generation != document_generation_ || !document_) return;
  if (writer_->busy()) {
    // Not a modal box inside a save: offered once the save has ended.
    connect(
        writer_.get(), &StudyWriter::busyChanged, this,
        [this, generation] { offerKeptDrafts(generation); }, Qt::SingleShotConnection);
    return;
  }
  // Once per study and annotator, marked before the box: rows may load again while it is open.
  const std::vector<KeptDraft> mine = workspace_.drafts_to_offer();
  if (mine.empty()) return;
  const std::string who = workspace_.annotator();
  QString latest;
  QStringList keys;
  for (const KeptDraft& k : mine) {
    latest = std::max(latest, QString::fromStdString(k.kept_at));
    keys << takeKey(k.annotation.take_id);
  }
  const QDateTime when = QDateTime::fromString(latest, Qt::ISODateWithMs);
  QMessageBox box(
      QMessageBox::Question, tr("Unsaved annotations"),
      tr("Restore %1 unsaved %2 of %3 from %4?")
          .arg(mine.size())
          .arg(mine.size() == 1 ? tr("draft") : tr("drafts"), me(),
               when.isValid() ? when.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                              : latest),
      QMessageBox::NoButton, this);
  box.setObjectName(QStringLiteral("restoreDraftsBox"));
  box.setInformativeText(
      tr("The studio stopped before they were saved or discarded. Takes: %1").arg(keyList(keys)));
  QPushButton* restore = box.addButton(QMessageBox::Yes);
  restore->setText(tr("Restore"));
  box.addButton(QMessageBox::Discard);
  box.setDefaultButton(restore);
  box.setEscapeButton(restore);  // closing the box must not throw work away
  const int answer = box.exec();
  if (generation != document_generation_ || !document_) return;
  if (answer == QMessageBox::Discard) {
    if (refuseWhileWriting()) return;
    keeper_->settleAnswering();
    for (const KeptDraft& k : mine) keeper_->forget(k.annotation.take_id, who);
    try {
      writer_->write([mine, who](Study& study) {
        study.transaction([&] {
          for (const KeptDraft& k : mine) study.discard_draft(k.annotation.take_id, who);
        });
      });
    } catch (const std::exception& e) {
      showError(this, tr("Drafts not discarded"), QString::fromUtf8(e.what()));
    }
    return;
  }
  // Not over a take edited while the box was open.
  for (Id take : workspace_.restore(mine))
    draftChanged(take);  // one equal to the saved version is removed from the file
  fillTable();
  showDraft();
}

}  // namespace pairlab::studio
