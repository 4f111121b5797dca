#include "app/studio/page.h"

#include <QMessageBox>

namespace pairlab::studio {

void showError(QWidget* parent, const QString& title, const QString& message) {
  // Non-blocking (open, not exec): a worker's error must not stall the event loop that
  // delivers the next one, and tests can read and close the box.
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, parent);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setObjectName(QStringLiteral("errorBox"));
  box->open();
}

}  // namespace pairlab::studio
