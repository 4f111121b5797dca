// The results table of the Train page: table 1's rows (trainer::report_table: one per split,
// method and configuration, grouped by split), our mean ± sd over seeds with the paper's number
// under it in each metric cell, so the whole table reads at 1280 px wide without a horizontal
// scroll. The cells' texts are the ones `pairlab report` prints (trainer::stat_text, runs_text).
#pragma once

#include <vector>

#include "trainer/report.h"

class QTableWidget;

namespace pairlab::studio {

// Column order of the table.
enum ResultColumn {
  kResultSplit,
  kResultMethod,
  kResultRuns,
  kResultLabels,
  kResultConfiguration,
  kResultRmse,
  kResultBone,
  kResultFrame,
  kResultHand,
  kResultJerk,
  kResultColumns
};

// Item data of the method cell: the method code (Qt::UserRole) and the runs' ids, newest last
// (kRunIdsRole, a QVariantList).
constexpr int kRunIdsRole = 0x0100 + 1;  // Qt::UserRole + 1

void setupResultsTable(QTableWidget* table);
void fillResultsTable(QTableWidget* table, const std::vector<trainer::ReportRow>& rows);

}  // namespace pairlab::studio
