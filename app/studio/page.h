// A page of the studio: one user task (participants, the grid, takes, and later clips,
// training, sessions). MainWindow knows pages only through this interface and the registry in
// pages.cpp; see docs/studio.md for adding one.
#pragma once

#include <QString>
#include <QWidget>

namespace pairlab::studio {

class StudyDocument;

class Page : public QWidget {
  Q_OBJECT
 public:
  using QWidget::QWidget;
  // The study just opened, or nullptr when it closed. The document stays valid until the next
  // call; pages connect to its change signals here and drop every pointer into it on nullptr.
  virtual void setDocument(StudyDocument* document) = 0;
  // The study is about to close (Close study, opening another, Quit): the page asks the user
  // to save or discard work not yet in the file. False when the user cancelled; the window
  // then keeps the study open.
  virtual bool maybeSave() { return true; }
};

// Shows a library error as a dialog; the one place pages turn exceptions into messages.
void showError(QWidget* parent, const QString& title, const QString& message);

}  // namespace pairlab::studio
