#include "app/studio/grid_page.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "annotate/review.h"
#include "app/studio/grid_model.h"
#include "app/studio/study_document.h"
#include "dataset/plan_change.h"

namespace pairlab::studio {
namespace {
QLabel* legendItem(const QString& name, const QColor& colour, QWidget* parent) {
  auto* label = new QLabel(name, parent);
  label->setStyleSheet(
      QStringLiteral("background: %1; padding: 2px 8px; border-radius: 3px;").arg(colour.name()));
  return label;
}
}  // namespace

GridPage::GridPage(QWidget* parent) : Page(parent) {
  grid_ = new GridModel(this);
  totals_ = new GridTotalsModel(this);
  grid_view_ = new QTableView(this);
  grid_view_->setModel(grid_);
  grid_view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  // One cell at a time: Enter or a double-click opens its takes.
  grid_view_->setSelectionMode(QAbstractItemView::SingleSelection);
  grid_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  grid_view_->horizontalHeader()->setDefaultSectionSize(46);
  grid_view_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  grid_view_->verticalHeader()->setDefaultSectionSize(22);
  totals_view_ = new QTableView(this);
  totals_view_->setModel(totals_);
  totals_view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  totals_view_->setSelectionMode(QAbstractItemView::NoSelection);
  // Each column as wide as its header and numbers, the view as wide as its columns (a fixed
  // 460 px cut "recorded", "accepted", "complete"); the rest goes to the grid.
  totals_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  totals_view_->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
  totals_view_->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  totals_view_->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Expanding);
  totals_view_->verticalHeader()->setDefaultSectionSize(22);
  caption_ = new QLabel(this);
  caption_->setObjectName(QStringLiteral("gridCaption"));
  hint_ = new QLabel(this);
  hint_->setObjectName(QStringLiteral("gridHint"));
  hint_->setWordWrap(true);
  plan_button_ = new QPushButton(tr("Make plan…"), this);
  plan_button_->setObjectName(QStringLiteral("makePlan"));
  connect(plan_button_, &QPushButton::clicked, this, &GridPage::planRequested);
  connect(grid_view_, &QTableView::activated, this, &GridPage::onActivated);
  connect(grid_view_, &QTableView::doubleClicked, this, &GridPage::onActivated);

  auto* legend = new QHBoxLayout;
  legend->addWidget(new QLabel(tr("Cell colour: most urgent repetition; number: takes."), this));
  for (CellStatus s :
       {CellStatus::Pending, CellStatus::Recorded, CellStatus::Accepted, CellStatus::Rejected})
    legend->addWidget(legendItem(statusName(s), statusColor(s), this));
  legend->addWidget(legendItem(tr("skipped"), skippedColor(), this));
  legend->addStretch(1);

  auto* right = new QVBoxLayout;
  right->addWidget(new QLabel(tr("Totals (plan cells by status)"), this));
  right->addWidget(totals_view_, 1);
  auto* body = new QHBoxLayout;
  body->addWidget(grid_view_, 1);
  body->addLayout(right, 0);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(caption_);
  auto* empty = new QHBoxLayout;
  empty->addWidget(hint_, 1);
  empty->addWidget(plan_button_);
  layout->addLayout(empty);
  layout->addLayout(legend);
  layout->addLayout(body, 1);
  setDocument(nullptr);
}

void GridPage::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) {
    connect(document_, &StudyDocument::planChanged, this, &GridPage::refresh);
    connect(document_, &StudyDocument::participantsChanged, this, &GridPage::refresh);
    connect(document_, &StudyDocument::reviewsChanged, this, &GridPage::refreshReviews);
  }
  refresh();
}

void GridPage::refreshReviews() {
  std::map<Id, CellReview> reviews;
  if (document_) {
    for (const Take& t : document_->snapshot().takes) {
      if (!t.plan_cell_id || t.source == TakeSource::Generated) continue;
      CellReview& r = reviews[*t.plan_cell_id];
      if (const auto* review = document_->review(t.id)) {
        switch (review->state) {
          case annotate::ReviewState::Accepted:
            ++r.accepted;
            break;
          case annotate::ReviewState::Rejected:
            ++r.rejected;
            break;
          case annotate::ReviewState::Undecided:
            ++r.undecided;
            break;
          case annotate::ReviewState::Unannotated:
            break;
        }
        r.disagreements += review->settlement == annotate::Settlement::Disagreement ? 1 : 0;
        r.adjudicated += review->settlement == annotate::Settlement::Adjudicated ? 1 : 0;
      }
      r.unsaved += document_->unsaved(t.id) ? 1 : 0;
    }
  }
  grid_->setReviews(std::move(reviews));
}

bool GridPage::activate(int row, int column) {
  const QModelIndex index = grid_->index(row, column);
  if (!index.isValid() ||
      grid_->data(index, GridModel::PlanCellsRole).value<QList<qint64>>().isEmpty())
    return false;
  onActivated(index);
  return true;
}

void GridPage::onActivated(const QModelIndex& index) {
  const auto cells = grid_->data(index, GridModel::PlanCellsRole).value<QList<qint64>>();
  if (cells.isEmpty()) return;
  emit cellActivated(cells, grid_->data(index, GridModel::LabelRole).toString());
}

void GridPage::refresh() {
  GridSummary summary;
  if (document_) {
    const StudySnapshot& s = document_->snapshot();
    summary = summarize_grid(s.participants, s.pairings, s.conditions, s.cells, s.takes);
  }
  totals_->setSummary(summary);
  caption_->setText(document_ ? (summary.rows.size() == 1
                                     ? tr("%1 pairing x %2 conditions, %3 plan cells, %4 takes")
                                     : tr("%1 pairings x %2 conditions, %3 plan cells, %4 takes"))
                                    .arg(summary.rows.size())
                                    .arg(summary.columns.size())
                                    .arg(summary.total.counts.cells())
                                    .arg(summary.total.counts.takes)
                              : tr("No study open."));
  grid_->setSummary(std::move(summary));
  std::set<Id> skipped;
  if (document_) {
    for (const PlanCell& cell : document_->snapshot().cells)
      if (document_->snapshot().isSkipped(cell)) skipped.insert(cell.id);
  }
  grid_->setSkipped(std::move(skipped));
  refreshReviews();
  // What to do next when there is nothing to show yet, or when someone joined after the plan.
  const bool no_plan = document_ && document_->snapshot().cells.empty();
  const int people = document_ ? static_cast<int>(document_->snapshot().participants.size()) : 0;
  QStringList outside;
  if (document_ && !no_plan) {
    PlanState state;
    state.participants = document_->snapshot().participants;
    state.pairings = document_->snapshot().pairings;
    state.cells = document_->snapshot().cells;
    for (const Participant& p : participants_outside_plan(state))
      outside << QString::fromStdString(p.code);
  }
  plan_button_->setText(no_plan ? tr("Make plan…") : tr("Extend plan…"));
  plan_button_->setVisible(document_ != nullptr);
  plan_button_->setEnabled(people >= 2);
  hint_->setVisible(no_plan || !outside.isEmpty());
  if (!no_plan) {
    hint_->setText(tr("Not in the plan yet: %1. Extend plan… adds their pairings; the cells "
                      "there are stay as they are.")
                       .arg(outside.join(QStringLiteral(", "))));
  } else {
    hint_->setText(people >= 2 ? tr("No plan yet: Make plan… pairs the %1 participants and lays "
                                    "out the 15 conditions.")
                                     .arg(people)
                               : tr("No plan yet: add at least 2 participants on the Participants "
                                    "page, then Make plan…"));
  }
}

}  // namespace pairlab::studio
