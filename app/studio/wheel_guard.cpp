#include "app/studio/wheel_guard.h"

#include <QAbstractScrollArea>
#include <QAbstractSpinBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QEvent>
#include <QWheelEvent>
#include <QWidget>

namespace pairlab::studio {
namespace {

class WheelGuard : public QObject {
 public:
  using QObject::QObject;

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override {
    if (event->type() != QEvent::Wheel) return false;
    auto* field = qobject_cast<QWidget*>(watched);
    if (!field || field->hasFocus()) return false;
    // The nearest scroll area scrolls instead; its viewport is where the wheel would have gone.
    for (QWidget* up = field->parentWidget(); up; up = up->parentWidget()) {
      if (auto* area = qobject_cast<QAbstractScrollArea*>(up)) {
        QCoreApplication::sendEvent(area->viewport(), event);
        event->accept();
        return true;
      }
    }
    // None: the field ignores the wheel, which goes on to its parents.
    event->ignore();
    return true;
  }
};

WheelGuard* guard() {
  static auto* instance = new WheelGuard(QCoreApplication::instance());
  return instance;
}

}  // namespace

void takeWheelOnlyWhenFocused(QWidget* field) {
  field->setFocusPolicy(Qt::StrongFocus);  // not WheelFocus: the wheel never takes the focus
  field->installEventFilter(guard());
}

void takeWheelOnlyWhenFocusedIn(QWidget* form) {
  for (auto* box : form->findChildren<QAbstractSpinBox*>()) takeWheelOnlyWhenFocused(box);
  for (auto* box : form->findChildren<QComboBox*>()) takeWheelOnlyWhenFocused(box);
}

}  // namespace pairlab::studio
