#include "tests/studio/modal.h"

#include <QApplication>
#include <QDialog>
#include <QElapsedTimer>
#include <QMessageBox>
#include <QPointer>
#include <QTimer>
#include <QtTest>
#include <cstdio>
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

void closeModalsLeftUnanswered(int after_ms) {
  auto* timer = new QTimer(QApplication::instance());
  timer->setInterval(1000);
  auto seen = std::make_shared<QPointer<QWidget>>();
  auto since = std::make_shared<QElapsedTimer>();
  QObject::connect(timer, &QTimer::timeout, [after_ms, seen, since] {
    QWidget* modal = QApplication::activeModalWidget();
    if (modal != seen->data()) {
      *seen = modal;
      since->start();
      return;
    }
    if (!modal || since->elapsed() < after_ms) return;
    QString text;
    if (auto* box = qobject_cast<QMessageBox*>(modal)) text = box->text();
    std::fprintf(stderr,
                 "studio_test: a modal %s '%s' titled '%s' was left unanswered for %d s: %s\n",
                 modal->metaObject()->className(), qPrintable(modal->objectName()),
                 qPrintable(modal->windowTitle()), after_ms / 1000, qPrintable(text));
    if (auto* dialog = qobject_cast<QDialog*>(modal))
      dialog->reject();
    else
      modal->close();
    since->start();
  });
  timer->start();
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
