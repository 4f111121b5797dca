// Study > Clean every take…: one cleaning step on every take's recipe, all or none (a lab
// bridges and smooths the takes of PairLab's tracker before training: docs/annotation.md,
// "Takes of PairLab's tracker").
#include <QComboBox>
#include <QDialog>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <filesystem>

#include "annotate/cleaning.h"
#include "annotate/recipe.h"
#include "app/studio/background_task.h"
#include "app/studio/clips_page.h"
#include "app/studio/dialog_form.h"
#include "app/studio/page.h"
#include "app/studio/study_actions.h"
#include "app/studio/study_document.h"
#include "dataset/study.h"

namespace pairlab::studio {

bool StudyActions::cleanEveryTake(const CleaningStep& step, const QString& annotator) {
  if (!ready(tr("Clean every take"))) return false;
  const std::string name = annotator.trimmed().toStdString();
  if (name.empty()) {
    showError(dialogs_, tr("Clean every take"), tr("Name the annotator the steps are kept under."));
    return false;
  }
  const auto path = document_->path();
  return task_->run<QString>(
      [path, step, name](TaskContext& ctx) {
        ctx.report(-1, "Adding " + step.operation + " to every take's recipe…");
        Study study = Study::open(path);
        const int takes = annotate::add_cleaning_to_every_take(study, step, name);
        return QString::fromStdString(step.operation + " " + step.parameters + " added to " +
                                      std::to_string(takes) + " takes under " + name);
      },
      [this](QString summary) { emit done(summary); });
}

void StudyActions::askCleanEveryTake() {
  if (!document_) return;
  QDialog dialog(dialogs_);
  QFormLayout* form =
      dialogForm(dialog, QStringLiteral("cleanEveryTakeDialog"), tr("Clean every take"));
  auto* operation = new QComboBox(&dialog);
  operation->setObjectName(QStringLiteral("operation"));
  operation->addItem(tr("fill gaps"), QStringLiteral("fill-gaps"));
  operation->addItem(tr("smooth (Savitzky-Golay)"), QStringLiteral("smooth"));
  auto* max_gap = new QSpinBox(&dialog);
  max_gap->setObjectName(QStringLiteral("maxGap"));
  max_gap->setRange(1, 100000);
  max_gap->setValue(5);  // the CLI's default
  max_gap->setSuffix(tr(" frames"));
  auto* window = new QSpinBox(&dialog);
  window->setObjectName(QStringLiteral("window"));
  window->setRange(3, 1001);
  window->setSingleStep(2);  // odd
  window->setValue(annotate::SmoothingParameters{}.window);
  window->setSuffix(tr(" frames"));
  auto* annotator = new QLineEdit(ClipsPage::rememberedAnnotator(), &dialog);
  annotator->setObjectName(QStringLiteral("annotator"));
  form->addRow(tr("Step"), operation);
  form->addRow(tr("Longest gap filled"), max_gap);
  form->addRow(tr("Smoothing window"), window);
  form->addRow(tr("Annotator"), annotator);
  auto* advice = new QLabel(
      tr("Takes of PairLab's tracker: fill gaps up to 200 frames, then smooth over 15."), &dialog);
  advice->setWordWrap(true);
  form->addRow(advice);
  const auto show_parameters = [=] {
    const bool fill = operation->currentData().toString() == QStringLiteral("fill-gaps");
    max_gap->setEnabled(fill);
    window->setEnabled(!fill);
  };
  connect(operation, &QComboBox::currentIndexChanged, &dialog, show_parameters);
  show_parameters();
  if (dialog.exec() != QDialog::Accepted) return;
  CleaningStep step;
  if (operation->currentData().toString() == QStringLiteral("fill-gaps")) {
    step = annotate::fill_gaps_step(max_gap->value());
  } else {
    annotate::SmoothingParameters smoothing;
    smoothing.window = window->value() | 1;  // odd: an even value typed is the next odd one
    step = annotate::smooth_step(smoothing);
  }
  cleanEveryTake(step, annotator->text());
}

}  // namespace pairlab::studio
