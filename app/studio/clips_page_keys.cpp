// The Clips page: the edits behind the buttons and keys, the keys themselves and moving along the
// list.
#include <QApplication>
#include <QKeyEvent>
#include <QShowEvent>
#include <QTableView>

#include "app/studio/clips_page.h"
#include "app/studio/timeline.h"

namespace pairlab::studio {

void ClipsPage::setContact(int frame) {
  edit([frame](annotate::AnnotationDraft& d) { d.set_contact(frame); });
}

void ClipsPage::setContactHere() {
  setContact(timeline_->frame());
}

void ClipsPage::jumpToSuggestedContact() {
  if (suggested_contact_) timeline_->setFrame(*suggested_contact_);
}

void ClipsPage::setHandA(Hand hand) {
  edit([hand](annotate::AnnotationDraft& d) { d.set_hand_a(hand); });
}

void ClipsPage::setHandB(Hand hand) {
  edit([hand](annotate::AnnotationDraft& d) { d.set_hand_b(hand); });
}

void ClipsPage::toggleFlag(QualityFlag flag) {
  edit([flag](annotate::AnnotationDraft& d) { d.toggle_flag(flag); });
}

void ClipsPage::setTrimStartHere() {
  const int f = timeline_->frame();
  edit([f](annotate::AnnotationDraft& d) { d.set_trim_start(f); });
}

void ClipsPage::setTrimEndHere() {
  const int f = timeline_->frame();
  edit([f](annotate::AnnotationDraft& d) { d.set_trim_end(f); });
}

void ClipsPage::setAccepted(std::optional<bool> accepted) {
  edit([accepted](annotate::AnnotationDraft& d) { d.set_accepted(accepted); });
}

void ClipsPage::undo() {
  if (refuseWhileWriting()) return;
  if (auto* d = workspace_.editable_draft(shown_take_)) {
    d->undo();
    draftChanged(shown_take_);
  }
  showDraft();
}

void ClipsPage::redo() {
  if (refuseWhileWriting()) return;
  if (auto* d = workspace_.editable_draft(shown_take_)) {
    d->redo();
    draftChanged(shown_take_);
  }
  showDraft();
}

bool ClipsPage::moveClip(int delta) {
  const int from = table_->currentIndex().row();
  for (int r = from + delta; r >= 0 && r < model_->rowCount(); r += delta) {
    if (table_->isRowHidden(r)) continue;
    table_->selectRow(r);
    table_->setCurrentIndex(model_->index(r, 0));
    return true;
  }
  return false;
}

bool ClipsPage::nextClip() {
  return moveClip(1);
}

bool ClipsPage::previousClip() {
  return moveClip(-1);
}

bool ClipsPage::saveAndNext() {
  if (!save()) return false;
  nextClip();
  return true;
}

void ClipsPage::showEvent(QShowEvent* event) {
  Page::showEvent(event);
  if (event->spontaneous()) return;  // the window came back: the focus is where it was
  QWidget* focus = QApplication::focusWidget();
  if (!focus || !isAncestorOf(focus)) table_->setFocus(Qt::OtherFocusReason);
}

void ClipsPage::openTake(Id take_id) {
  selectTake(take_id);
  table_->setFocus();
}

bool ClipsPage::eventFilter(QObject* watched, QEvent* event) {
  if (watched == table_ && event->type() == QEvent::KeyPress) {
    auto* key = static_cast<QKeyEvent*>(event);
    switch (key->key()) {
      case Qt::Key_Up:
      case Qt::Key_Down:
      case Qt::Key_PageUp:
      case Qt::Key_PageDown:
      case Qt::Key_Tab:
      case Qt::Key_Backtab:
        break;  // the list's own
      default:
        keyPressEvent(key);
        return true;
    }
  }
  return Page::eventFilter(watched, event);
}

void ClipsPage::keyPressEvent(QKeyEvent* event) {
  const auto mods = event->modifiers();
  if (event->key() == Qt::Key_Down && !(mods & Qt::ControlModifier)) {
    nextClip();
    return;
  }
  if (event->key() == Qt::Key_Up && !(mods & Qt::ControlModifier)) {
    previousClip();
    return;
  }
  if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) {
    saveAndNext();
    return;
  }
  const bool ctrl = mods & Qt::ControlModifier;
  if (ctrl && event->key() == Qt::Key_Z) {
    (mods & Qt::ShiftModifier) ? redo() : undo();
    return;
  }
  if (ctrl && event->key() == Qt::Key_Y) return redo();
  if (ctrl && event->key() == Qt::Key_S) {
    save();
    return;
  }
  switch (event->key()) {
    case Qt::Key_J:
      return jumpToSuggestedContact();
    case Qt::Key_C:
      return setContactHere();
    case Qt::Key_1:
      return setHandA(Hand::Left);
    case Qt::Key_2:
      return setHandA(Hand::Right);
    case Qt::Key_3:
      return setHandA(Hand::Both);
    case Qt::Key_7:
      return setHandB(Hand::Left);
    case Qt::Key_8:
      return setHandB(Hand::Right);
    case Qt::Key_9:
      return setHandB(Hand::Both);
    case Qt::Key_BracketLeft:
      return setTrimStartHere();
    case Qt::Key_BracketRight:
      return setTrimEndHere();
    case Qt::Key_G:
      return toggleFlag(kFlagTrackingGlitch);
    case Qt::Key_O:
      return toggleFlag(kFlagOcclusion);
    case Qt::Key_S:
      return toggleFlag(kFlagPersonsSwapped);
    case Qt::Key_N:
      return toggleFlag(kFlagIncomplete);
    case Qt::Key_T:
      return toggleFlag(kFlagOther);
    case Qt::Key_A:
      return setAccepted(true);
    case Qt::Key_X:
      return setAccepted(false);
    case Qt::Key_D:
      return adjudicateShown();
    default:
      break;
  }
  if (!timeline_->handleKey(event->key(), mods)) Page::keyPressEvent(event);
}

}  // namespace pairlab::studio
