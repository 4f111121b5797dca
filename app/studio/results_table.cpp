#include "app/studio/results_table.h"

#include <QHeaderView>
#include <QTableView>

namespace pairlab::studio {

void setupResultsTable(QTableView* table, ResultsModel* model) {
  table->setObjectName(QStringLiteral("resultsTable"));
  table->setModel(model);
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->setSelectionBehavior(QAbstractItemView::SelectRows);
  table->setSelectionMode(QAbstractItemView::SingleSelection);
  table->setWordWrap(true);
  table->verticalHeader()->hide();
  table->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  auto* header = table->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::ResizeToContents);
  // The two long texts wrap inside the width that is left; the numbers keep theirs.
  header->setSectionResizeMode(kResultMethod, QHeaderView::Stretch);
  header->setSectionResizeMode(kResultConfiguration, QHeaderView::Stretch);
  header->setStretchLastSection(false);
  table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // Rows grow to their wrapped texts each time the rows are read again.
  QObject::connect(model, &QAbstractItemModel::modelReset, table,
                   [table] { table->resizeRowsToContents(); });
}

}  // namespace pairlab::studio
