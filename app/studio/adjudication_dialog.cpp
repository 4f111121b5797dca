#include "app/studio/adjudication_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QVBoxLayout>

#include "annotate/records.h"
#include "annotate/review.h"
#include "app/studio/adjudication_model.h"

namespace pairlab::studio {
namespace {

void fillHands(QComboBox* box) {
  box->addItem(QStringLiteral("-"));
  for (Hand h : {Hand::Left, Hand::Right, Hand::Both})
    box->addItem(QString(hand_code(h)), static_cast<int>(h));
}
std::optional<Hand> handOf(const QComboBox* box) {
  const QVariant v = box->currentData();
  if (!v.isValid()) return std::nullopt;
  return static_cast<Hand>(v.toInt());
}
void showHand(QComboBox* box, const std::optional<Hand>& h) {
  box->setCurrentIndex(h ? box->findData(static_cast<int>(*h)) : 0);
}

}  // namespace

AdjudicationDialog::AdjudicationDialog(const QString& take_name,
                                       const std::map<std::string, Annotation>& current,
                                       int frame_count, const QString& adjudicator, QWidget* parent)
    : QDialog(parent) {
  setObjectName(QStringLiteral("adjudicationDialog"));
  setWindowTitle(tr("Adjudicate %1").arg(take_name));
  for (const auto& [name, a] : current) {
    // An earlier adjudication is listed too: it may be kept, or replaced by a new choice.
    if (annotate::is_person(name)) people_.push_back(a);
  }

  table_ = new QTableView(this);
  table_->setObjectName(QStringLiteral("adjudicationVersions"));
  model_ = new AdjudicationVersionsModel(people_, table_);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->resizeColumnsToContents();
  table_->horizontalHeader()->setStretchLastSection(true);

  contact_ = new QSpinBox(this);
  contact_->setObjectName(QStringLiteral("adjudicatedContact"));
  // -1 reads "-": the chosen version may have no contact, and the adjudicator may keep it so.
  contact_->setRange(-1, std::max(0, frame_count - 1));
  contact_->setSpecialValueText(QStringLiteral("-"));
  hand_a_ = new QComboBox(this);
  hand_b_ = new QComboBox(this);
  fillHands(hand_a_);
  fillHands(hand_b_);
  status_ = new QComboBox(this);
  status_->setObjectName(QStringLiteral("adjudicatedStatus"));
  status_->addItem(AdjudicationVersionsModel::statusText(std::nullopt));
  status_->addItem(AdjudicationVersionsModel::statusText(true), true);
  status_->addItem(AdjudicationVersionsModel::statusText(false), false);
  name_ = new QLineEdit(adjudicator, this);
  name_->setObjectName(QStringLiteral("adjudicatorName"));
  name_->setPlaceholderText(tr("your name"));

  auto* form = new QFormLayout;
  form->addRow(tr("Contact frame"), contact_);
  form->addRow(tr("Hand of A"), hand_a_);
  form->addRow(tr("Hand of B"), hand_b_);
  form->addRow(tr("Status"), status_);
  form->addRow(tr("Adjudicator"), name_);

  problem_ = new QLabel(this);
  problem_->setWordWrap(true);
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  buttons_->button(QDialogButtonBox::Ok)->setText(tr("Use this version for training"));
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Choose the version training uses; amend it where you decide "
                                  "otherwise. Every version stays in the history."),
                               this));
  layout->addWidget(table_, 1);
  layout->addLayout(form);
  layout->addWidget(problem_);
  layout->addWidget(buttons_);
  resize(640, 420);

  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) { choose(current.isValid() ? current.row() : -1); });
  connect(name_, &QLineEdit::textChanged, this, &AdjudicationDialog::check);
  choose(-1);
}

void AdjudicationDialog::choose(int row) {
  const bool any = row >= 0 && row < static_cast<int>(people_.size());
  for (QWidget* w : std::initializer_list<QWidget*>{contact_, hand_a_, hand_b_, status_})
    w->setEnabled(any);
  if (any) {
    const Annotation& a = people_[static_cast<std::size_t>(row)];
    contact_->setValue(a.contact_frame.value_or(-1));
    showHand(hand_a_, a.hand_a);
    showHand(hand_b_, a.hand_b);
    status_->setCurrentIndex(!a.accepted ? 0 : *a.accepted ? 1 : 2);
  }
  check();
}

void AdjudicationDialog::check() {
  QString problem;
  if (table_->currentIndex().row() < 0)
    problem = tr("Choose a version in the list.");
  else if (name_->text().trimmed().isEmpty())
    problem = tr("Give your name as the adjudicator.");
  problem_->setText(problem);
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
}

std::optional<Annotation> AdjudicationDialog::chosen() const {
  const int row = table_->currentIndex().row();
  if (row < 0 || row >= static_cast<int>(people_.size())) return std::nullopt;
  Annotation a = people_[static_cast<std::size_t>(row)];
  a.contact_frame = contact_->value() < 0 ? std::nullopt : std::optional(contact_->value());
  a.hand_a = handOf(hand_a_);
  a.hand_b = handOf(hand_b_);
  const QVariant status = status_->currentData();
  a.accepted = status.isValid() ? std::optional(status.toBool()) : std::nullopt;
  return a;
}

QString AdjudicationDialog::adjudicator() const {
  return name_->text().trimmed();
}

}  // namespace pairlab::studio
