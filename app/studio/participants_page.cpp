#include "app/studio/participants_page.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>
#include <algorithm>
#include <exception>
#include <set>

#include "app/studio/participant_dialog.h"
#include "app/studio/participant_model.h"
#include "app/studio/study_document.h"
#include "app/studio/study_writer.h"

namespace pairlab::studio {

ParticipantsPage::ParticipantsPage(QWidget* parent) : Page(parent) {
  model_ = new ParticipantModel(this);
  view_ = new QTableView(this);
  view_->setModel(model_);
  view_->setSelectionBehavior(QAbstractItemView::SelectRows);
  view_->setSelectionMode(QAbstractItemView::SingleSelection);
  view_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  view_->verticalHeader()->hide();
  view_->horizontalHeader()->setStretchLastSection(true);
  add_ = new QPushButton(tr("Add…"), this);
  edit_ = new QPushButton(tr("Edit…"), this);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(new QLabel(tr("Participants are kept by pseudonymous code only."), this), 1);
  // The next step of a new study, where the user just added the people.
  plan_ = new QPushButton(tr("Make plan…"), this);
  plan_->setObjectName(QStringLiteral("participantsMakePlan"));
  connect(plan_, &QPushButton::clicked, this, &ParticipantsPage::planRequested);
  // Add…, Edit… and Delete… stay where they are when the plan button appears or its text
  // becomes "Extend plan…" (a click meant for Add… landed elsewhere): it keeps its room while
  // hidden and is as wide as its longer text.
  QSizePolicy keep_room = plan_->sizePolicy();
  keep_room.setRetainSizeWhenHidden(true);
  plan_->setSizePolicy(keep_room);
  {
    int widest = 0;
    for (const QString& text : {tr("Make plan…"), tr("Extend plan…")}) {
      plan_->setText(text);
      widest = std::max(widest, plan_->sizeHint().width());
    }
    plan_->setText(tr("Make plan…"));
    plan_->setFixedWidth(widest);
  }
  remove_ = new QPushButton(tr("Delete…"), this);
  remove_->setObjectName(QStringLiteral("deleteParticipant"));
  remove_->setToolTip(tr("Delete a participant no take names, with their plan cells"));
  buttons->addWidget(add_);
  buttons->addWidget(edit_);
  buttons->addWidget(remove_);
  buttons->addWidget(plan_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(buttons);
  layout->addWidget(view_, 1);

  connect(add_, &QPushButton::clicked, this, [this] { openAddDialog(); });
  connect(edit_, &QPushButton::clicked, this, [this] {
    const auto rows = view_->selectionModel()->selectedRows();
    if (!rows.isEmpty()) openEditDialog(rows.first().row());
  });
  connect(remove_, &QPushButton::clicked, this, [this] {
    const auto rows = view_->selectionModel()->selectedRows();
    if (!rows.isEmpty()) askRemove(rows.first().row());
  });
  connect(view_, &QTableView::doubleClicked, this,
          [this](const QModelIndex& index) { openEditDialog(index.row()); });
  setDocument(nullptr);
}

ParticipantsPage::~ParticipantsPage() = default;

void ParticipantsPage::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  writer_.reset(document_ ? new StudyWriter(document_->path()) : nullptr);
  if (document_) {
    connect(document_, &StudyDocument::participantsChanged, this, &ParticipantsPage::refresh);
    connect(document_, &StudyDocument::planChanged, this, &ParticipantsPage::refresh);
  }
  add_->setEnabled(document_ != nullptr);
  edit_->setEnabled(document_ != nullptr);
  remove_->setEnabled(document_ != nullptr);
  refresh();
}

void ParticipantsPage::refresh() {
  model_->setParticipants(document_ ? document_->snapshot().participants
                                    : std::vector<Participant>{});
  view_->resizeColumnsToContents();
  // Make plan… once two people are there; Extend plan… once the plan is made, for those who
  // join later (or to change the repetitions).
  const bool planned = document_ && !document_->snapshot().cells.empty();
  plan_->setText(planned ? tr("Extend plan…") : tr("Make plan…"));
  plan_->setToolTip(planned ? tr("Add pairings for participants not in the plan, or change the "
                                 "repetitions of cells without takes (Study > Make plan)")
                            : tr("Pair the participants and lay out the 15 conditions (Study > "
                                 "Make plan)"));
  plan_->setVisible(document_ && document_->snapshot().participants.size() >= 2);
  remove_->setEnabled(document_ != nullptr && model_->rowCount() > 0);
}

ParticipantDialog* ParticipantsPage::openAddDialog() {
  if (!document_) return nullptr;
  Participant fresh;
  // Suggest the next free code in the P01, P02, ... series; the user may type any other.
  for (int n = model_->rowCount() + 1;; ++n) {
    fresh.code = (n < 10 ? "P0" : "P") + std::to_string(n);
    bool used = false;
    for (const Participant& p : model_->participants()) used = used || p.code == fresh.code;
    if (!used) break;
  }
  return openDialog(fresh);
}

ParticipantDialog* ParticipantsPage::openEditDialog(int row) {
  if (!document_ || row < 0 || row >= model_->rowCount()) return nullptr;
  return openDialog(model_->participantAt(row));
}

ParticipantDialog* ParticipantsPage::openDialog(const Participant& initial) {
  auto* dialog = new ParticipantDialog(initial, document_->snapshot().participants, this);
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this, [this, dialog] { store(dialog->participant()); });
  dialog->open();
  return dialog;
}

void ParticipantsPage::askRemove(int row) {
  if (!document_ || row < 0 || row >= model_->rowCount()) return;
  const Participant p = model_->participantAt(row);
  std::set<Id> theirs;
  for (const Pairing& g : document_->snapshot().pairings) {
    if (g.participant_a == p.id || g.participant_b == p.id) theirs.insert(g.id);
  }
  int cells = 0;
  for (const PlanCell& c : document_->snapshot().cells) cells += theirs.count(c.pairing_id) ? 1 : 0;
  const QString code = QString::fromStdString(p.code);
  const QString text =
      cells > 0 ? tr("Delete participant %1 and their %2 plan cells?").arg(code).arg(cells)
                : tr("Delete participant %1?").arg(code);
  if (QMessageBox::question(this, tr("Delete participant"), text) != QMessageBox::Yes) return;
  remove(p.id);
}

bool ParticipantsPage::remove(Id participant) {
  if (!document_) return false;
  bool removed = false;
  try {
    // The store refuses a participant any take names, whatever this snapshot shows.
    writer_->write([participant](Study& study) { study.delete_participant(participant); });
    removed = true;
  } catch (const std::exception& e) {
    showError(this, tr("Participant not deleted"), QString::fromUtf8(e.what()));
  }
  try {
    document_->reloadParticipants();
    document_->reloadPlan();
  } catch (const std::exception& e) {
    showError(this, tr("Participants not read"), QString::fromUtf8(e.what()));
  }
  return removed;
}

bool ParticipantsPage::store(const Participant& participant) {
  if (!document_) return false;
  bool stored = false;
  try {
    writer_->write([participant](Study& study) {
      if (participant.id == 0) {
        study.add_participant(participant);
      } else {
        study.update_participant(participant);
      }
    });
    stored = true;
  } catch (const std::exception& e) {
    showError(this, tr("Participant not saved"), QString::fromUtf8(e.what()));
  }
  try {
    document_->reloadParticipants();  // show what the file holds now, either way
  } catch (const std::exception& e) {
    showError(this, tr("Participants not read"), QString::fromUtf8(e.what()));
  }
  return stored;
}

}  // namespace pairlab::studio
