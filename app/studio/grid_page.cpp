#include "app/studio/grid_page.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QVBoxLayout>

#include "app/studio/grid_model.h"
#include "app/studio/study_document.h"

namespace pairlab::studio {
namespace {
QLabel* legendItem(CellStatus status, QWidget* parent) {
  auto* label = new QLabel(statusName(status), parent);
  label->setStyleSheet(QStringLiteral("background: %1; padding: 2px 8px; border-radius: 3px;")
                           .arg(statusColor(status).name()));
  return label;
}
}  // namespace

GridPage::GridPage(QWidget* parent) : Page(parent) {
  grid_ = new GridModel(this);
  totals_ = new GridTotalsModel(this);
  grid_view_ = new QTableView(this);
  grid_view_->setModel(grid_);
  grid_view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  grid_view_->setSelectionMode(QAbstractItemView::NoSelection);
  grid_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  grid_view_->horizontalHeader()->setDefaultSectionSize(52);
  grid_view_->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  grid_view_->verticalHeader()->setDefaultSectionSize(22);
  totals_view_ = new QTableView(this);
  totals_view_->setModel(totals_);
  totals_view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  totals_view_->setSelectionMode(QAbstractItemView::NoSelection);
  totals_view_->horizontalHeader()->setDefaultSectionSize(64);
  totals_view_->verticalHeader()->setDefaultSectionSize(22);
  caption_ = new QLabel(this);

  auto* legend = new QHBoxLayout;
  legend->addWidget(new QLabel(tr("Cell colour: least finished repetition; number: takes."), this));
  for (CellStatus s :
       {CellStatus::Pending, CellStatus::Recorded, CellStatus::Accepted, CellStatus::Rejected})
    legend->addWidget(legendItem(s, this));
  legend->addStretch(1);

  auto* right = new QVBoxLayout;
  right->addWidget(new QLabel(tr("Totals (plan cells by status)"), this));
  right->addWidget(totals_view_, 1);
  auto* body = new QHBoxLayout;
  body->addWidget(grid_view_, 3);
  body->addLayout(right, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(caption_);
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
  }
  refresh();
}

void GridPage::refresh() {
  GridSummary summary;
  if (document_) {
    const StudySnapshot& s = document_->snapshot();
    summary = summarize_grid(s.participants, s.pairings, s.conditions, s.cells, s.takes);
  }
  totals_->setSummary(summary);
  caption_->setText(document_ ? tr("%1 pairings x %2 conditions, %3 plan cells, %4 takes")
                                    .arg(summary.rows.size())
                                    .arg(summary.columns.size())
                                    .arg(summary.total.counts.cells())
                                    .arg(summary.total.counts.takes)
                              : tr("No study open."));
  grid_->setSummary(std::move(summary));
}

}  // namespace pairlab::studio
