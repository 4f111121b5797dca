// Grid: the plan as a matrix of pairings x the 15 conditions, each cell coloured by the status
// of its repetitions and showing its number of takes, with totals per hand combination and
// per height beside it.
#pragma once

#include "app/studio/page.h"

class QLabel;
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

 private:
  void refresh();

  StudyDocument* document_ = nullptr;
  GridModel* grid_;
  GridTotalsModel* totals_;
  QTableView* grid_view_;
  QTableView* totals_view_;
  QLabel* caption_;
};

}  // namespace pairlab::studio
