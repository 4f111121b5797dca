#include "app/studio/participant_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDateEdit>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QStringList>
#include <QVBoxLayout>

#include "app/studio/participant_model.h"
#include "dataset/names.h"

namespace pairlab::studio {

ParticipantDialog::ParticipantDialog(const Participant& initial, std::vector<Participant> existing,
                                     QWidget* parent)
    : QDialog(parent), initial_(initial), existing_(std::move(existing)) {
  setWindowTitle(initial.id == 0 ? tr("Add participant") : tr("Edit participant"));
  code_ = new QLineEdit(QString::fromStdString(initial.code), this);
  code_->setPlaceholderText(tr("pseudonymous code, e.g. P07"));
  height_ = new QDoubleSpinBox(this);
  // The spin box allows a little beyond the rule so a wrong value gets a message, not a clamp.
  height_->setRange(0.5, 2.8);
  height_->setDecimals(2);
  height_->setSingleStep(0.01);
  height_->setSuffix(tr(" m"));
  height_->setValue(initial.height_m);
  handedness_ = new QComboBox(this);
  for (Handedness h : {Handedness::Right, Handedness::Left, Handedness::Mixed})
    handedness_->addItem(handednessName(h), static_cast<int>(h));
  handedness_->setCurrentIndex(handedness_->findData(static_cast<int>(initial.handedness)));
  consent_recorded_ = new QCheckBox(tr("recorded"), this);
  consent_date_ = new QDateEdit(this);
  consent_date_->setDisplayFormat(QStringLiteral("yyyy-MM-dd"));
  consent_date_->setCalendarPopup(true);
  const QDate date = QDate::fromString(QString::fromStdString(initial.consent_date), Qt::ISODate);
  consent_recorded_->setChecked(date.isValid());
  consent_date_->setDate(date.isValid() ? date : QDate::currentDate());
  consent_date_->setEnabled(date.isValid());
  connect(consent_recorded_, &QCheckBox::toggled, consent_date_, &QWidget::setEnabled);
  note_ = new QLineEdit(QString::fromStdString(initial.note), this);

  auto* consent_row = new QHBoxLayout;
  consent_row->addWidget(consent_recorded_);
  consent_row->addWidget(consent_date_, 1);
  auto* form = new QFormLayout;
  form->addRow(tr("Code"), code_);
  form->addRow(tr("Height"), height_);
  form->addRow(tr("Handedness"), handedness_);
  form->addRow(tr("Consent date"), consent_row);
  form->addRow(tr("Note"), note_);

  problems_ = new QLabel(this);
  problems_->setObjectName(QStringLiteral("problems"));
  problems_->setStyleSheet(QStringLiteral("color: #b71c1c;"));
  problems_->setWordWrap(true);
  problems_->hide();

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &ParticipantDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &ParticipantDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(problems_);
  layout->addWidget(buttons);
}

Participant ParticipantDialog::participant() const {
  Participant p = initial_;
  p.code = code_->text().trimmed().toStdString();
  p.height_m = height_->value();
  p.handedness = static_cast<Handedness>(handedness_->currentData().toInt());
  p.consent_date = consent_recorded_->isChecked()
                       ? consent_date_->date().toString(Qt::ISODate).toStdString()
                       : std::string();
  p.note = note_->text().trimmed().toStdString();
  return p;
}

QString ParticipantDialog::problemText() const {
  return problems_->isHidden() ? QString() : problems_->text();
}

void ParticipantDialog::accept() {
  const auto problems = participant_problems(participant(), existing_);
  if (problems.empty()) {
    QDialog::accept();
    return;
  }
  QStringList lines;
  for (const auto& p : problems) lines << QString::fromStdString(p);
  problems_->setText(lines.join(QLatin1Char('\n')));
  problems_->show();
}

}  // namespace pairlab::studio
