#include "app/studio/study_actions.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <filesystem>
#include <map>
#include <sstream>

#include "annotate/suggest_study.h"
#include "app/studio/background_task.h"
#include "app/studio/dialog_form.h"
#include "app/studio/page.h"
#include "app/studio/study_document.h"
#include "dataset/csv.h"
#include "formats/bvh.h"
#include "formats/c3d.h"
#include "formats/eaf.h"
#include "formats/format_table.h"
#include "formats/interchange.h"
#include "formats/ntu.h"

namespace pairlab::studio {
namespace {

namespace fs = std::filesystem;

QString text(const std::ostringstream& out) {
  return QString::fromStdString(out.str());
}

// A line edit with a Browse… button beside it.
QLineEdit* pathRow(QDialog& dialog, QFormLayout* form, const QString& label,
                   const std::function<QString()>& browse) {
  auto* edit = new QLineEdit(&dialog);
  edit->setObjectName(QStringLiteral("path"));
  edit->setMinimumWidth(320);
  auto* pick = new QPushButton(QObject::tr("Browse…"), &dialog);
  QObject::connect(pick, &QPushButton::clicked, &dialog, [edit, browse] {
    const QString chosen = browse();
    if (!chosen.isEmpty()) edit->setText(chosen);
  });
  auto* row = new QHBoxLayout;
  row->addWidget(edit, 1);
  row->addWidget(pick);
  form->addRow(label, row);
  return edit;
}

// The fields the Make plan and Extend plan dialogs share: the pairing rule, the repetitions,
// the total and the preview line.
struct PlanFields {
  QComboBox* pairing;
  QSpinBox* repetitions;
  QSpinBox* total;
  QLabel* preview;
};

PlanFields planFields(QDialog& dialog, PairingRule rule, int repetitions_now) {
  auto* pairing = new QComboBox(&dialog);
  pairing->setObjectName(QStringLiteral("pairing"));
  pairing->addItem(QObject::tr("ring: each person once A, once B"), QStringLiteral("ring"));
  pairing->addItem(QObject::tr("all pairs"), QStringLiteral("all-pairs"));
  pairing->setCurrentIndex(rule == PairingRule::Ring ? 0 : 1);
  auto* repetitions = new QSpinBox(&dialog);
  repetitions->setObjectName(QStringLiteral("repetitions"));
  repetitions->setRange(1, 1000);
  repetitions->setValue(repetitions_now);
  auto* total = new QSpinBox(&dialog);
  total->setObjectName(QStringLiteral("total"));
  total->setRange(0, 10000000);
  total->setSpecialValueText(QObject::tr("default"));
  auto* preview = new QLabel(&dialog);
  preview->setObjectName(QStringLiteral("preview"));
  return {pairing, repetitions, total, preview};
}

}  // namespace

// The formats `pairlab import/export --format` know, from the one table both use.
QStringList importFormats() {
  QStringList out;
  for (const std::string& code : formats::import_formats()) out << QString::fromStdString(code);
  return out;
}
QStringList exportFormats() {
  QStringList out;
  for (const std::string& code : formats::export_formats()) out << QString::fromStdString(code);
  return out;
}

StudyActions::StudyActions(QWidget* dialogs, QObject* parent)
    : QObject(parent), dialogs_(dialogs), task_(new BackgroundTask(this)) {
  connect(task_, &BackgroundTask::failed, this, [this](const QString& message) {
    showError(dialogs_, tr("%1 failed").arg(running_), message);
    emit failed(message);
  });
  connect(task_, &BackgroundTask::cancelled, this, [this] { emit cancelled(running_); });
  // What a job wrote is in the file whether it ended, failed or was cancelled part-way
  // (suggestions keep the takes done): the pages show the file.
  connect(task_, &BackgroundTask::finished, this, [this] {
    if (!document_) return;
    document_->reloadParticipants();
    document_->reloadPlan();
    document_->reloadTakes();
  });
}

void StudyActions::setDocument(StudyDocument* document) {
  if (document_ != document && task_->running()) task_->cancel();
  document_ = document;
}

bool StudyActions::busy() const {
  return task_->running();
}

void StudyActions::cancel() {
  task_->cancel();
}

bool StudyActions::ready(const QString& what) {
  if (!document_) {
    showError(dialogs_, tr("%1: no study").arg(what), tr("Open or create a study first."));
    return false;
  }
  if (task_->running()) {
    showError(dialogs_, tr("%1: busy").arg(what),
              tr("%1 is still running; wait for it or cancel it.").arg(running_));
    return false;
  }
  running_ = what;
  return true;
}

bool StudyActions::makePlan(PairingRule pairing, int repetitions, std::optional<int> total) {
  if (!ready(tr("Make plan"))) return false;
  const auto path = document_->path();
  return task_->run<QString>(
      [path, pairing, repetitions, total](TaskContext& ctx) {
        ctx.report(0.2, "Writing the plan…");
        Study study = Study::open(path);
        const WrittenPlan written = write_study_plan(study, pairing, repetitions, total);
        std::ostringstream out;
        out << "planned " << written.cells.size() << " takes over " << written.pairings.size()
            << " pairings (" << pairing_rule_code(pairing) << ", up to " << repetitions
            << " repetitions)";
        return text(out);
      },
      [this](QString summary) { emit done(summary); });
}

bool StudyActions::changePlan(const PlanUpdate& update) {
  if (!ready(update.kind == PlanChangeKind::Extend ? tr("Extend plan") : tr("Re-plan")))
    return false;
  const auto path = document_->path();
  return task_->run<QString>(
      [path, update](TaskContext& ctx) {
        ctx.report(0.2, "Changing the plan…");
        Study study = Study::open(path);
        return QString::fromStdString(update_plan(study, update).summary());
      },
      [this](QString summary) { emit done(summary); });
}

bool StudyActions::makeSplit(const SplitOptions& options) {
  if (!ready(tr("Make split"))) return false;
  const auto path = document_->path();
  return task_->run<QString>(
      [path, options](TaskContext& ctx) {
        ctx.report(0.2, "Writing the split…");
        Study study = Study::open(path);
        const Split split = write_split(study, options);
        std::ostringstream out;
        out << "split " << split.name << ": " << split.train.size() << " train, "
            << split.test.size() << " test takes (" << split_kind_code(split.kind) << ", seed "
            << split.seed << ")";
        return text(out);
      },
      [this](QString summary) {
        emit splitsChanged();
        emit done(summary);
      });
}

bool StudyActions::suggestAll() {
  if (!ready(tr("Suggest contacts"))) return false;
  const auto path = document_->path();
  return task_->run<QString>(
      [path](TaskContext& ctx) {
        Study study = Study::open(path);
        const std::vector<Take> takes = annotate::takes_to_suggest(study);
        ctx.report(0.0, "Suggesting contact frames and hands of " + std::to_string(takes.size()) +
                            " takes…");
        const auto report = annotate::suggest_and_save(
            study, takes,
            [&ctx](int done, int total) {
              ctx.report(
                  static_cast<double>(done) / total,
                  "Suggested " + std::to_string(done) + " of " + std::to_string(total) + " takes…");
            },
            ctx.stop_token());
        std::ostringstream out;
        out << report.takes.size() << " takes, " << report.saved << " new suggestions";
        return text(out);
      },
      [this](QString summary) { emit done(summary); });
}

bool StudyActions::importInto(const ImportRequest& request) {
  if (!ready(tr("Import"))) return false;
  if (!importFormats().contains(request.format)) {
    showError(dialogs_, tr("Import"), tr("Unknown import format '%1'.").arg(request.format));
    return false;
  }
  const auto path = document_->path();
  const fs::path from = request.path.toStdString();
  formats::ImportRequest job;
  job.format = request.format.toStdString();
  job.path = from;
  job.skip_damaged = request.skip_damaged;
  for (const QString& code : request.ntu_actions) {
    const auto action = formats::parse_ntu_action(code.trimmed().toStdString());
    if (!action) {
      showError(dialogs_, tr("Import"), tr("'%1' is not an NTU action (e.g. A058).").arg(code));
      return false;
    }
    job.ntu_actions.push_back(*action);
  }
  return task_->run<std::optional<QString>>(
      [path, job](TaskContext& ctx) mutable -> std::optional<QString> {
        Study study = Study::open(path);
        ctx.report(-1, "Importing " + job.path.filename().string() + " (" + job.format + ")…");
        job.progress = [&ctx](int done, int total) {
          if (total > 0)
            ctx.report(static_cast<double>(done) / total,
                       "files " + std::to_string(done) + "/" + std::to_string(total));
          return !ctx.cancelled();
        };
        try {
          // The same call as `pairlab import`: one transaction, so a cancel (or a refusal)
          // leaves the study as it was.
          const auto result = formats::import_into(study, job);
          std::string warnings;  // what the import assumed (NTU: heights, handedness)
          for (const auto& w : result.warnings) warnings += "; " + w;
          return QString::fromStdString(result.summary + result.details) +
                 QStringLiteral(" from ") + QString::fromStdString(job.path.string() + warnings);
        } catch (const Cancelled&) {
          return std::nullopt;
        }
      },
      [this](std::optional<QString> summary) {
        if (summary) emit done(*summary);
      });
}

bool StudyActions::exportTo(const ExportRequest& request) {
  if (!ready(tr("Export"))) return false;
  if (!exportFormats().contains(request.format)) {
    showError(dialogs_, tr("Export"), tr("Unknown export format '%1'.").arg(request.format));
    return false;
  }
  const fs::path folder = request.folder.toStdString();
  if (request.folder.isEmpty() || fs::exists(folder)) {
    running_.clear();
    showError(dialogs_, tr("Export"),
              tr("Export into a new folder: '%1' already exists.").arg(request.folder));
    return false;
  }
  const auto path = document_->path();
  formats::ExportRequest job;
  job.format = request.format.toStdString();
  job.folder = folder;
  job.notes = request.with_notes;
  for (auto it = request.options.begin(); it != request.options.end(); ++it) {
    job.options[it.key().toStdString()] = it.value().toStdString();
  }
  return task_->run<std::optional<QString>>(
      [path, job](TaskContext& ctx) mutable -> std::optional<QString> {
        const Study study = Study::open(path, StudyAccess::ReadOnly);
        ctx.report(-1, "Exporting as " + job.format + " to " + job.folder.string() + "…");
        job.progress = [&ctx](int done, int total) {
          if (total > 0)
            ctx.report(static_cast<double>(done) / total,
                       "takes " + std::to_string(done) + "/" + std::to_string(total));
          return !ctx.cancelled();
        };
        try {
          // The same call as `pairlab export`: written into a new folder renamed into place,
          // so a cancel leaves nothing behind.
          const auto result = formats::export_from(study, job);
          return QString::fromStdString(result.summary + result.details);  // what was left out
        } catch (const Cancelled&) {
          return std::nullopt;
        }
      },
      [this](std::optional<QString> summary) {
        if (summary) emit done(*summary);
      });
}

void StudyActions::askPlan() {
  if (!document_) return;
  if (!document_->snapshot().cells.empty()) {
    askPlanChange();
    return;
  }
  QDialog dialog(dialogs_);
  QFormLayout* form = dialogForm(dialog, QStringLiteral("planDialog"), tr("Make plan"));
  const int people = static_cast<int>(document_->snapshot().participants.size());
  const PlanFields fields = planFields(dialog, PairingRule::Ring, PlanRule{}.repetitions);
  QComboBox* pairing = fields.pairing;
  QSpinBox* repetitions = fields.repetitions;
  QSpinBox* total = fields.total;
  QLabel* preview = fields.preview;
  form->addRow(tr("Participants"), new QLabel(QString::number(people), &dialog));
  form->addRow(tr("Pairings"), pairing);
  form->addRow(tr("Repetitions"), repetitions);
  form->addRow(tr("Takes (0: default)"), total);
  form->addRow(preview);
  auto rule = [=] {
    return plan_rule_for(people,
                         pairing_rule_from_code(pairing->currentData().toString().toStdString()),
                         repetitions->value(),
                         total->value() > 0 ? std::optional<int>(total->value()) : std::nullopt);
  };
  auto update = [=, this, &dialog] {
    QString line;
    bool ok = false;
    try {
      const Plan plan = make_plan(rule());
      line = (plan.pairings.size() == 1 ? tr("%1 pairing, %2 takes to record")
                                        : tr("%1 pairings, %2 takes to record"))
                 .arg(plan.pairings.size())
                 .arg(plan.cells.size());
      ok = true;
    } catch (const std::exception& e) {
      line = QString::fromUtf8(e.what());
    }
    if (!document_->snapshot().cells.empty()) {
      line = tr("The study already has a plan (%1 cells).").arg(document_->snapshot().cells.size());
      ok = false;
    }
    preview->setText(line);
    if (auto* box = dialog.findChild<QDialogButtonBox*>())
      box->button(QDialogButtonBox::Ok)->setEnabled(ok);
  };
  connect(pairing, &QComboBox::currentIndexChanged, &dialog, update);
  connect(repetitions, &QSpinBox::valueChanged, &dialog, update);
  connect(total, &QSpinBox::valueChanged, &dialog, update);
  update();
  if (dialog.exec() != QDialog::Accepted) return;
  makePlan(pairing_rule_from_code(pairing->currentData().toString().toStdString()),
           repetitions->value(),
           total->value() > 0 ? std::optional<int>(total->value()) : std::nullopt);
}

void StudyActions::askPlanChange() {
  const StudySnapshot& snapshot = document_->snapshot();
  PlanState state;
  state.participants = snapshot.participants;
  state.pairings = snapshot.pairings;
  state.cells = snapshot.cells;
  state.takes = snapshot.takes;  // the write checks again, generated takes included
  const auto outside = participants_outside_plan(state);
  QDialog dialog(dialogs_);
  QFormLayout* form = dialogForm(dialog, QStringLiteral("planDialog"), tr("Extend plan"));
  auto* change = new QComboBox(&dialog);
  change->setObjectName(QStringLiteral("change"));
  change->addItem(tr("Add pairings for the participants not in the plan"),
                  QStringLiteral("extend"));
  change->addItem(tr("Change the repetitions of the cells without takes"),
                  QStringLiteral("replan"));
  change->setCurrentIndex(outside.empty() ? 1 : 0);
  QStringList codes;
  for (const Participant& p : outside) codes << QString::fromStdString(p.code);
  auto* joining =
      new QLabel(codes.isEmpty() ? tr("none") : codes.join(QStringLiteral(", ")), &dialog);
  joining->setObjectName(QStringLiteral("joining"));
  const PlanFields fields = planFields(dialog, plan_pairing_rule(state), plan_repetitions(state));
  QComboBox* pairing = fields.pairing;
  QSpinBox* repetitions = fields.repetitions;
  QSpinBox* total = fields.total;
  QLabel* preview = fields.preview;
  preview->setWordWrap(true);
  preview->setMinimumWidth(420);
  form->addRow(
      tr("Plan"),
      new QLabel(
          tr("%1 cells, up to %2 repetitions").arg(state.cells.size()).arg(plan_repetitions(state)),
          &dialog));
  form->addRow(tr("Change"), change);
  form->addRow(tr("Not in the plan"), joining);
  form->addRow(tr("Pairings"), pairing);
  form->addRow(tr("Repetitions"), repetitions);
  form->addRow(tr("Takes (0: default)"), total);
  form->addRow(preview);
  auto update = [=] {
    PlanUpdate u;
    u.kind = change->currentData().toString() == QStringLiteral("extend") ? PlanChangeKind::Extend
                                                                          : PlanChangeKind::Replan;
    u.repetitions = repetitions->value();
    if (u.kind == PlanChangeKind::Extend) {
      u.pairing = pairing_rule_from_code(pairing->currentData().toString().toStdString());
    } else if (total->value() > 0) {
      u.total = total->value();
    }
    return u;
  };
  auto refresh = [=, &dialog] {
    const bool extending = update().kind == PlanChangeKind::Extend;
    pairing->setEnabled(extending);
    total->setEnabled(!extending);
    bool ok = false;
    try {
      preview->setText(QString::fromStdString(plan_change(state, update()).summary()));
      ok = true;
    } catch (const std::exception& e) {
      preview->setText(QString::fromUtf8(e.what()));
    }
    if (auto* box = dialog.findChild<QDialogButtonBox*>())
      box->button(QDialogButtonBox::Ok)->setEnabled(ok);
  };
  connect(change, &QComboBox::currentIndexChanged, &dialog, refresh);
  connect(pairing, &QComboBox::currentIndexChanged, &dialog, refresh);
  connect(repetitions, &QSpinBox::valueChanged, &dialog, refresh);
  connect(total, &QSpinBox::valueChanged, &dialog, refresh);
  refresh();
  if (dialog.exec() != QDialog::Accepted) return;
  changePlan(update());
}

void StudyActions::askSplit() {
  if (!document_) return;
  QDialog dialog(dialogs_);
  QFormLayout* form = dialogForm(dialog, QStringLiteral("splitDialog"), tr("Make split"));
  auto* name = new QLineEdit(&dialog);
  name->setObjectName(QStringLiteral("name"));
  name->setPlaceholderText(tr("kind-seed"));
  auto* kind = new QComboBox(&dialog);
  kind->setObjectName(QStringLiteral("kind"));
  kind->addItem(tr("stratified by condition"), QStringLiteral("stratified"));
  kind->addItem(tr("participant-disjoint"), QStringLiteral("participant-disjoint"));
  auto* seed = new QSpinBox(&dialog);
  seed->setObjectName(QStringLiteral("seed"));
  seed->setRange(0, 1000000);
  auto* fraction = new QDoubleSpinBox(&dialog);
  fraction->setObjectName(QStringLiteral("testFraction"));
  fraction->setRange(0.01, 0.99);
  fraction->setSingleStep(0.05);
  fraction->setValue(SplitOptions{}.test_fraction);
  int complete = 0;
  for (const Take& t : document_->snapshot().takes)
    complete += t.status == TakeStatus::Complete ? 1 : 0;
  form->addRow(tr("Complete takes"), new QLabel(QString::number(complete), &dialog));
  form->addRow(tr("Name"), name);
  form->addRow(tr("Kind"), kind);
  form->addRow(tr("Seed"), seed);
  form->addRow(tr("Test share"), fraction);
  // Typing starts in Name (the first key went to the seed and made a split called "1").
  name->setFocus();
  if (dialog.exec() != QDialog::Accepted) return;
  SplitOptions options;
  options.name = name->text().trimmed().toStdString();
  options.kind = split_kind_from_code(kind->currentData().toString().toStdString());
  options.seed = static_cast<unsigned>(seed->value());
  options.test_fraction = fraction->value();
  makeSplit(options);
}

void StudyActions::askImport() {
  if (!document_) return;
  QDialog dialog(dialogs_);
  QFormLayout* form = dialogForm(dialog, QStringLiteral("importDialog"), tr("Import"));
  auto* format = new QComboBox(&dialog);
  format->setObjectName(QStringLiteral("format"));
  for (const formats::Format& f : formats::format_table()) {
    if (f.import) format->addItem(QString::fromStdString(f.label), QString::fromStdString(f.name));
  }
  form->addRow(tr("Format"), format);
  QLineEdit* path = pathRow(dialog, form, tr("From"), [&dialog] {
    return QFileDialog::getExistingDirectory(&dialog, tr("Import from folder"));
  });
  auto* actions = new QLineEdit(&dialog);
  actions->setObjectName(QStringLiteral("actions"));
  actions->setPlaceholderText(tr("NTU: A058,A059 (empty: all)"));
  auto* skip = new QCheckBox(tr("NTU: skip damaged files"), &dialog);
  skip->setObjectName(QStringLiteral("skipDamaged"));
  form->addRow(tr("Actions"), actions);
  form->addRow(skip);
  if (dialog.exec() != QDialog::Accepted) return;
  ImportRequest request;
  request.format = format->currentData().toString();
  request.path = path->text();
  if (!actions->text().trimmed().isEmpty())
    request.ntu_actions = actions->text().split(',', Qt::SkipEmptyParts);
  request.skip_damaged = skip->isChecked();
  importInto(request);
}

void StudyActions::askExport() {
  if (!document_) return;
  QDialog dialog(dialogs_);
  QFormLayout* form = dialogForm(dialog, QStringLiteral("exportDialog"), tr("Export"));
  auto* format = new QComboBox(&dialog);
  format->setObjectName(QStringLiteral("format"));
  for (const formats::Format& f : formats::format_table()) {
    if (f.exporter)
      format->addItem(QString::fromStdString(f.label), QString::fromStdString(f.name));
  }
  form->addRow(tr("Format"), format);
  // Each format's own options (TRC's units), a combo per name, usable when the format has it.
  std::map<std::string, QComboBox*> options;
  for (const formats::Format& f : formats::format_table()) {
    for (const formats::FormatOption& option : f.export_options) {
      if (options.count(option.name)) continue;
      auto* combo = new QComboBox(&dialog);
      combo->setObjectName(QStringLiteral("option_") + QString::fromStdString(option.name));
      combo->setToolTip(QString::fromStdString(option.help));
      for (const std::string& c : option.choices) combo->addItem(QString::fromStdString(c));
      form->addRow(QString::fromStdString(option.name), combo);
      options[option.name] = combo;
    }
  }
  const auto enable_options = [format, options] {
    const formats::Format* chosen =
        formats::find_format(format->currentData().toString().toStdString());
    for (const auto& [name, combo] : options) {
      bool has = false;
      for (const auto& o : chosen ? chosen->export_options : std::vector<formats::FormatOption>{})
        has = has || o.name == name;
      combo->setEnabled(has);
    }
  };
  QObject::connect(format, &QComboBox::currentIndexChanged, &dialog, enable_options);
  enable_options();
  QLineEdit* folder = pathRow(dialog, form, tr("New folder"), [&dialog] {
    return QFileDialog::getSaveFileName(&dialog, tr("Export to a new folder"));
  });
  auto* notes =
      new QCheckBox(tr("CSV, ELAN: include free-text notes (may identify people)"), &dialog);
  notes->setObjectName(QStringLiteral("withNotes"));
  form->addRow(notes);
  if (dialog.exec() != QDialog::Accepted) return;
  ExportRequest request;
  request.format = format->currentData().toString();
  request.folder = folder->text();
  request.with_notes = notes->isChecked();
  for (const auto& [name, combo] : options) {
    if (combo->isEnabled()) request.options[QString::fromStdString(name)] = combo->currentText();
  }
  exportTo(request);
}

}  // namespace pairlab::studio
