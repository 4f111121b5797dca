#include "app/studio/results_table.h"

#include <QHeaderView>
#include <QObject>
#include <QTableWidget>

namespace pairlab::studio {
namespace {

QString meanSd(const trainer::Stat& s, int decimals) {
  return QString::fromStdString(trainer::stat_text(s, decimals));
}

QString withPaper(const QString& ours, std::optional<double> paper, int decimals) {
  if (!paper) return ours;
  return ours + QObject::tr("\npaper %1").arg(*paper, 0, 'f', decimals);
}

}  // namespace

void setupResultsTable(QTableWidget* table) {
  table->setObjectName(QStringLiteral("resultsTable"));
  table->setColumnCount(kResultColumns);
  table->setHorizontalHeaderLabels(
      {QObject::tr("split"), QObject::tr("method"), QObject::tr("runs"), QObject::tr("labels"),
       QObject::tr("configuration"), QObject::tr("RMSE cm"), QObject::tr("bone std cm"),
       QObject::tr("contact frame"), QObject::tr("hand cm"), QObject::tr("jerk cm")});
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
}

void fillResultsTable(QTableWidget* table, const std::vector<trainer::ReportRow>& rows) {
  table->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const auto& row = rows[r];
    const auto paper = [&](double trainer::PaperRow::*field) -> std::optional<double> {
      if (!row.paper) return std::nullopt;
      return (*row.paper).*field;
    };
    const QString cells[kResultColumns] = {
        QString::fromStdString(row.split),
        QString::fromStdString(trainer::method_title(row.method)),
        QString::fromStdString(trainer::runs_text(row)),
        QString::fromStdString(row.labels),
        QString::fromStdString(row.configuration),
        withPaper(meanSd(row.rmse_cm, 2), paper(&trainer::PaperRow::rmse_cm), 2),
        withPaper(meanSd(row.bone_std_cm, 2), paper(&trainer::PaperRow::bone_std_cm), 2),
        withPaper(meanSd(row.contact_frame_error, 2),
                  paper(&trainer::PaperRow::contact_frame_error), 2),
        withPaper(meanSd(row.hand_error_cm, 1), paper(&trainer::PaperRow::hand_error_cm), 1),
        row.jerk_cm.n ? QString::number(row.jerk_cm.mean, 'f', 3) : QStringLiteral("—")};
    QVariantList runs;
    for (Id id : row.run_ids) runs << QVariant::fromValue<qlonglong>(id);
    for (int c = 0; c < kResultColumns; ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (c == kResultMethod) {
        item->setData(Qt::UserRole, QString::fromStdString(trainer::method_code(row.method)));
        item->setData(kRunIdsRole, runs);
      }
      if (c >= kResultRmse) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      if (c == kResultRuns && row.seeds != row.runs)
        item->setToolTip(
            QObject::tr("Runs of one configuration with the same seed repeat one "
                        "experiment: the mean and spread are over distinct seeds."));
      table->setItem(r, c, item);
    }
  }
  table->resizeRowsToContents();
}

}  // namespace pairlab::studio
