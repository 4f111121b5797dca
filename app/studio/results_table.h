// The results table of the Train page: table 1's layout (trainer::report_table), our mean ± sd
// over runs beside the paper's numbers.
#pragma once

#include <vector>

#include "trainer/report.h"

class QTableWidget;

namespace pairlab::studio {

// Column order of the table.
enum ResultColumn {
  kResultMethod,
  kResultRuns,
  kResultLabels,
  kResultRmse,
  kResultBone,
  kResultFrame,
  kResultHand,
  kResultJerk,
  kResultPaper,
  kResultColumns
};

void setupResultsTable(QTableWidget* table);
void fillResultsTable(QTableWidget* table, const std::vector<trainer::ReportRow>& rows);

}  // namespace pairlab::studio
