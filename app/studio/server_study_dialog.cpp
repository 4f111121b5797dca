#include "app/studio/server_study_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "dataset/study.h"
#include "dataset/study_location.h"

namespace pairlab::studio {

ServerStudyDialog::ServerStudyDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Open server study"));
  auto* layout = new QVBoxLayout(this);
  auto* intro =
      new QLabel(tr("The study's location on a PostgreSQL server, for example\n"
                    "postgresql://ana@lab-server/pairlab or postgresql:///pairlab?service=lab.\n"
                    "The password comes from ~/.pgpass (or PGPASSFILE), never from here."),
                 this);
  layout->addWidget(intro);
  edit_ = new QLineEdit(this);
  edit_->setObjectName(QStringLiteral("serverLocationEdit"));
  edit_->setPlaceholderText(QStringLiteral("postgresql://user@host/database"));
  layout->addWidget(edit_);
  problem_ = new QLabel(this);
  problem_->setObjectName(QStringLiteral("serverLocationProblem"));
  problem_->setWordWrap(true);
  layout->addWidget(problem_);
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Open | QDialogButtonBox::Cancel, this);
  layout->addWidget(buttons_);
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(edit_, &QLineEdit::textChanged, this, &ServerStudyDialog::check);
  check();
}

QString ServerStudyDialog::location() const {
  return edit_->text().trimmed();
}

QString ServerStudyDialog::problem() const {
  const std::string text = location().toStdString();
  if (text.empty()) return tr("Type the study's postgresql:// location.");
  if (!StudyLocation::is_server_text(text)) {
    return tr(
        "A server location starts with postgresql:// (a study file opens with Open "
        "study…).");
  }
  try {
    StudyLocation::parse(text);
  } catch (const StudyError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

void ServerStudyDialog::check() {
  const QString why = problem();
  // An empty field is no mistake yet: only the button says so.
  problem_->setText(location().isEmpty() ? QString() : why);
  buttons_->button(QDialogButtonBox::Open)->setEnabled(why.isEmpty());
}

}  // namespace pairlab::studio
