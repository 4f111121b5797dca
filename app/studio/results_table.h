// The view of table 1 on the Train page (results_model.h holds its rows and texts): one row
// selected at a time, the method and configuration wrapping in the width the numbers leave, so
// the whole table reads at 1280 px wide without a horizontal scroll.
#pragma once

#include "app/studio/results_model.h"

class QTableView;

namespace pairlab::studio {

void setupResultsTable(QTableView* table, ResultsModel* model);

}  // namespace pairlab::studio
