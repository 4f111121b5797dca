#include "app/studio/train_page_form.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QSpinBox>
#include <cmath>

#include "trainer/method.h"
#include "trainer/method_schema.h"
#include "trainer/train_workspace.h"

namespace pairlab::studio {

using trainer::FieldKind;
using trainer::HyperField;

namespace {

// The widget's bounds for an entry: its range, an open end one step of the shown decimals inside.
struct FieldBounds {
  double low = 0.0, high = 0.0, step = 1.0;
  int decimals = 0;
};

FieldBounds fieldBounds(const HyperField& field, double default_value) {
  FieldBounds b;
  b.low = field.low;
  b.high = field.high;
  if (field.kind == FieldKind::Real) {
    // Shares and rates (at most 1) need the decimals of a learning rate; weights and sizes read
    // better with three.
    b.decimals = field.high <= 1.0 ? 6 : 3;
    // A step a tenth of the default's order (3e-3 steps by 1e-4), else of the range's.
    const double scale = default_value > 0.0 ? default_value : (field.high - field.low) / 10.0;
    b.step =
        std::max(std::pow(10.0, std::floor(std::log10(scale)) - 1.0), std::pow(10.0, -b.decimals));
  }
  // An open end is not a value: the nearest one the widget can show inside it is.
  const double unit = std::pow(10.0, -b.decimals);
  if (field.low_open) b.low += unit;
  if (field.high_open) b.high -= unit;
  return b;
}

QString baseTooltip(const HyperField& field) {
  return QString::fromStdString(field.help + " (" + field.range_text() + "; pairlab train " +
                                field.flag() + ")");
}

// A value as the form shows it: a flag on or off, a number with the decimals it has.
QString valueText(const HyperField& field, double value) {
  if (field.kind == FieldKind::Flag) return value != 0.0 ? QObject::tr("on") : QObject::tr("off");
  return QLocale::system().toString(value, 'g', 6);
}

}  // namespace

HyperForm::HyperForm(QFormLayout* form, trainer::TrainWorkspace& workspace,
                     std::function<void(const QString&)> refused)
    : form_(form), workspace_(workspace), refused_(std::move(refused)) {
  for (const HyperField& field : trainer::hyper_schema()) {
    const FieldBounds b = fieldBounds(field, field.value(workspace_.hyper()));
    QWidget* w = nullptr;
    switch (field.kind) {
      case FieldKind::Whole: {
        auto* box = new QSpinBox;
        box->setRange(static_cast<int>(b.low), static_cast<int>(b.high));
        w = box;
        break;
      }
      case FieldKind::Seed:
      case FieldKind::Real: {
        // A seed is a double box with no decimals: QSpinBox stops at 2^31 - 1, seeds at 2^32 - 1.
        auto* box = new QDoubleSpinBox;
        box->setDecimals(b.decimals);
        box->setRange(b.low, b.high);
        box->setSingleStep(b.step);
        w = box;
        break;
      }
      case FieldKind::Flag:
        w = new QCheckBox;
        break;
    }
    w->setObjectName(QStringLiteral("trainField-") + QString::fromStdString(field.name));
    w->setToolTip(baseTooltip(field));
    form_->addRow(QString::fromStdString(field.label), w);
    rows_.emplace_back(&field, w);
  }
  for (const auto& [field_ptr, w] : rows_) {
    const HyperField* field = field_ptr;
    if (auto* box = qobject_cast<QSpinBox*>(w))
      QObject::connect(box, &QSpinBox::valueChanged, box,
                       [this, field](int v) { take(*field, v); });
    else if (auto* box = qobject_cast<QDoubleSpinBox*>(w))
      QObject::connect(box, &QDoubleSpinBox::valueChanged, box,
                       [this, field](double v) { take(*field, v); });
    else if (auto* box = qobject_cast<QCheckBox*>(w))
      QObject::connect(box, &QCheckBox::toggled, box,
                       [this, field](bool on) { take(*field, on ? 1.0 : 0.0); });
  }
  show();
}

void HyperForm::take(const HyperField& field, double value) {
  if (showing_) return;
  const std::string refused = workspace_.set(field.name, value);
  if (!refused.empty()) {
    refused_(QString::fromStdString(refused));
    show();  // the widget goes back to the value the run would get
    return;
  }
  // The fields the study's size decides may follow the change (the small-study limit), and this
  // one's note goes now that it is given; the widget being edited keeps its text as typed.
  show(widget(field.name));
}

void HyperForm::setTrainingTakes(std::optional<int> takes) {
  training_takes_ = takes;
  show();
}

QWidget* HyperForm::widget(const std::string& name) const {
  for (const auto& [field, w] : rows_)
    if (field->name == name) return w;
  return nullptr;
}

void HyperForm::show(const QWidget* editing) {
  showing_ = true;
  const trainer::HyperParameters& asked = workspace_.hyper();
  // The trainer's own rule, so the form shows what the run will store (trainer/study_runs.cpp).
  const trainer::HyperParameters used =
      training_takes_ ? trainer::for_training_set(trainer::method_from_code(workspace_.method()),
                                                  asked, *training_takes_)
                      : asked;
  for (const auto& [field, w] : rows_) {
    const double v = field->value(used);
    QString note;
    if (v != field->value(asked)) {
      note = QObject::tr("%1 training takes: %2").arg(*training_takes_).arg(valueText(*field, v));
      w->setToolTip(
          QObject::tr("%1 training takes are not a small study (small study below %2 takes), so a "
                      "run uses %3 here unless you set it.\n%4")
              .arg(*training_takes_)
              .arg(used.small_data_takes)
              .arg(valueText(*field, v), baseTooltip(*field)));
    } else {
      w->setToolTip(baseTooltip(*field));
    }
    if (auto* label = qobject_cast<QLabel*>(form_->labelForField(w))) {
      const QString name = QString::fromStdString(field->label);
      label->setText(note.isEmpty() ? name : name + QStringLiteral(" (") + note + ")");
    }
    if (w == editing) {
      // left as typed: its value is the one just taken
    } else if (auto* box = qobject_cast<QSpinBox*>(w))
      box->setValue(static_cast<int>(v));
    else if (auto* box = qobject_cast<QDoubleSpinBox*>(w))
      box->setValue(v);
    else if (auto* box = qobject_cast<QCheckBox*>(w))
      box->setChecked(v != 0.0);
    form_->setRowVisible(w, workspace_.uses(*field));
  }
  showing_ = false;
}

void HyperForm::setEnabled(bool enabled) {
  for (const auto& [field, w] : rows_) w->setEnabled(enabled);
}

}  // namespace pairlab::studio
