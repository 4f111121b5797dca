#include "tests/studio/modal.h"

#include <QApplication>
#include <QDialog>
#include <QPointer>
#include <QTimer>
#include <QtTest>
#include <memory>

namespace pairlab::studio::testing {

void windowManagerReactivates(QWidget* window) {
  window->activateWindow();
  if (!QTest::qWaitForWindowActive(window)) qWarning("the window did not become active again");
}

QTimer* whenModal(std::function<bool(QWidget*)> match, std::function<void(QWidget*)> answer) {
  auto* timer = new QTimer;
  timer->setInterval(10);
  auto answered = std::make_shared<bool>(false);
  QObject::connect(timer, &QTimer::timeout, [timer, match, answer, answered] {
    QWidget* modal = QApplication::activeModalWidget();
    if (!modal || !match(modal)) {
      if (*answered) {
        timer->stop();
        timer->deleteLater();
      }
      return;
    }
    if (*answered) timer->setInterval(200);  // a second answer only after the dialog had time
    *answered = true;
    QPointer<QWidget> owner = modal->parentWidget() ? modal->parentWidget()->window() : nullptr;
    answer(modal);
    QTimer::singleShot(0, [owner] {
      if (owner) windowManagerReactivates(owner);
    });
  });
  timer->start();
  return timer;
}

void whenDialog(const QString& name, std::function<void(QDialog*)> fill) {
  whenModal([name](QWidget* w) { return w->objectName() == name; },
            [fill](QWidget* w) {
              auto* dialog = qobject_cast<QDialog*>(w);
              fill(dialog);
              dialog->accept();
            });
}

}  // namespace pairlab::studio::testing
