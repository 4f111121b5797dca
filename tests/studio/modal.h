// Answering the studio's modal dialogs from a test, as a person at the desk would.
#pragma once

#include <QString>
#include <functional>

class QDialog;
class QTimer;
class QWidget;

namespace pairlab::studio::testing {

// A desktop's window manager gives the window back its activation when a modal dialog closes;
// the offscreen platform leaves no window active, and the page's keys (window shortcuts, as the
// Session page's Space) would go nowhere. This does what the window manager does.
void windowManagerReactivates(QWidget* window);

// Answers the next modal that `match`es once the event loop shows it, and answers it again for
// as long as it stays open: a file dialog still reading its folder on its own thread can drop
// the name it was given and stay open (a hang, 2026-12-21, stack in
// QFileDialog::getSaveFileName).
// Returns the answer's timer: a test that expects no such modal deletes it, so the answer does
// not wait on and take a later test's dialog.
QTimer* whenModal(std::function<bool(QWidget*)> match, std::function<void(QWidget*)> answer);

// A modal nobody answers blocks the test in its event loop until ctest kills the program, with
// no word of what it was (a NewStudyTest hang under a loaded suite, 2026-12-25). Every second,
// a modal open longer than `after_ms` is named on stderr (class, object name, title, text)
// and rejected, so the test fails where it waited instead of hanging.
void closeModalsLeftUnanswered(int after_ms);

// The next modal QDialog named `name`: `fill`, then OK.
void whenDialog(const QString& name, std::function<void(QDialog*)> fill);

}  // namespace pairlab::studio::testing
