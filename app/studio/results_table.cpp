#include "app/studio/results_table.h"

#include <QHeaderView>
#include <QObject>
#include <QTableWidget>

namespace pairlab::studio {
namespace {

QString meanSd(const trainer::Stat& s, int decimals) {
  if (s.n == 0) return QStringLiteral("—");
  return QStringLiteral("%1 ± %2").arg(s.mean, 0, 'f', decimals).arg(s.sd, 0, 'f', decimals);
}

}  // namespace

void setupResultsTable(QTableWidget* table) {
  table->setColumnCount(kResultColumns);
  table->setHorizontalHeaderLabels(
      {QObject::tr("method"), QObject::tr("runs"), QObject::tr("labels"), QObject::tr("RMSE cm"),
       QObject::tr("bone std cm"), QObject::tr("contact-frame error"), QObject::tr("hand error cm"),
       QObject::tr("jerk cm"), QObject::tr("paper (RMSE / bone / frame / hand)")});
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->verticalHeader()->hide();
  table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table->horizontalHeader()->setStretchLastSection(true);
}

void fillResultsTable(QTableWidget* table, const std::vector<trainer::ReportRow>& rows) {
  table->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const auto& row = rows[r];
    QString paper = QStringLiteral("—");
    if (row.paper) {
      paper = QStringLiteral("%1 / %2 / %3 / %4")
                  .arg(row.paper->rmse_cm, 0, 'f', 2)
                  .arg(row.paper->bone_std_cm, 0, 'f', 2)
                  .arg(row.paper->contact_frame_error, 0, 'f', 2)
                  .arg(row.paper->hand_error_cm, 0, 'f', 1);
    }
    const QString cells[kResultColumns] = {
        QString::fromStdString(trainer::method_title(row.method)),
        QString::number(row.runs),
        QString::fromStdString(row.labels),
        meanSd(row.rmse_cm, 2),
        meanSd(row.bone_std_cm, 2),
        meanSd(row.contact_frame_error, 2),
        meanSd(row.hand_error_cm, 1),
        row.jerk_cm.n ? QString::number(row.jerk_cm.mean, 'f', 3) : QStringLiteral("—"),
        paper};
    for (int c = 0; c < kResultColumns; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c == kResultMethod)
        item->setData(Qt::UserRole, QString::fromStdString(trainer::method_code(row.method)));
      table->setItem(r, c, item);
    }
  }
}

}  // namespace pairlab::studio
