// Grid: the plan as a matrix of pairings x the 15 conditions, each cell coloured by the status
// of its repetitions and showing its number of takes, with totals per hand combination and
// per height beside it.
#pragma once

#include "app/studio/page.h"

class QLabel;
class QModelIndex;
class QPushButton;
class QTableView;

namespace pairlab::studio {

class GridModel;
class GridTotalsModel;

class GridPage : public Page {
  Q_OBJECT
 public:
  explicit GridPage(QWidget* parent = nullptr);
  void setDocument(StudyDocument* document) override;

  GridModel* gridModel() const { return grid_; }
  GridTotalsModel* totalsModel() const { return totals_; }
  QTableView* gridView() const { return grid_view_; }
  QTableView* totalsView() const { return totals_view_; }
  QPushButton* planButton() const { return plan_button_; }
  // Opens a cell as a double-click or Enter would (cellActivated); false for an unplanned one.
  bool activate(int row, int column);

 signals:
  // "Make plan…" ("Extend plan…" once there is one): the window asks for the rule and writes or
  // changes the plan.
  void planRequested();
  // A cell's repetitions (plan cell ids) and its label, for the Takes page.
  void cellActivated(const QList<qint64>& plan_cells, const QString& label);

 private:
  void refresh();
  void refreshReviews();
  void onActivated(const QModelIndex& index);

  StudyDocument* document_ = nullptr;
  GridModel* grid_;
  GridTotalsModel* totals_;
  QTableView* grid_view_;
  QTableView* totals_view_;
  QLabel* caption_;
  QLabel* hint_;
  QPushButton* plan_button_;
};

}  // namespace pairlab::studio
