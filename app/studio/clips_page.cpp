#include "app/studio/clips_page.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QShowEvent>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>
#include <cmath>
#include <set>

#include "annotate/agreement.h"
#include "annotate/records.h"
#include "annotate/review.h"
#include "annotate/suggest.h"
#include "app/studio/adjudication_dialog.h"
#include "app/studio/background_task.h"
#include "app/studio/distance_plot.h"
#include "app/studio/draft_keeper.h"
#include "app/studio/list_detail_layout.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_document.h"
#include "app/studio/study_writer.h"
#include "app/studio/timeline.h"

namespace pairlab::studio {

struct ClipsPage::LoadedRows {
  std::vector<Row> rows;
  std::vector<KeptDraft> kept;
};

// A save as the worker did it: the draft saved there, and the take's versions read back after.
struct ClipsPage::Written {
  std::optional<annotate::AnnotationDraft> draft;
  std::vector<Annotation> history;
};

struct ClipsPage::LoadedTake {
  Id take_id = 0;
  std::vector<Frame> frames;
  std::vector<double> distance_m;
  std::optional<int> suggested_contact;
};

namespace {

const QString kAnnotatorSetting = QStringLiteral("clips/annotator");
QString frameText(const std::optional<int>& f) {
  return f ? QString::number(*f) : QString("-");
}

QPushButton* button(const QString& text, const QString& tip, QWidget* parent) {
  auto* b = new QPushButton(text, parent);
  b->setToolTip(tip);
  b->setFocusPolicy(Qt::NoFocus);  // keys stay with the page
  return b;
}

// What a version or draft says, for the boxes: "contact 64, hands L R, glitch, accepted".
QString annotationText(const Annotation& a) {
  QStringList parts;
  parts << QObject::tr("contact %1").arg(frameText(a.contact_frame));
  parts << QObject::tr("hands %1 %2")
               .arg(a.hand_a ? QString(hand_code(*a.hand_a)) : QString("-"),
                    a.hand_b ? QString(hand_code(*a.hand_b)) : QString("-"));
  if (a.trim_start || a.trim_end)
    parts << QObject::tr("trim %1:%2").arg(frameText(a.trim_start), frameText(a.trim_end));
  if (a.flags) parts << QString::fromStdString(annotate::flags_text(a.flags));
  parts << (!a.accepted   ? QObject::tr("undecided")
            : *a.accepted ? QObject::tr("accepted")
                          : QObject::tr("rejected"));
  return parts.join(QStringLiteral(", "));
}

QString keyList(const QStringList& keys) {
  constexpr int kShown = 6;
  QString text = keys.mid(0, kShown).join(QStringLiteral(", "));
  if (keys.size() > kShown) text += QObject::tr(" and %1 more").arg(keys.size() - kShown);
  return text;
}

}  // namespace

QString ClipsPage::rememberedAnnotator() {
  return QSettings().value(kAnnotatorSetting).toString();
}
void ClipsPage::setRememberedAnnotator(const QString& name) {
  QSettings().setValue(kAnnotatorSetting, name);
}

ClipsPage::ClipsPage(QWidget* parent) : Page(parent) {
  table_ = new QTableView(this);
  model_ = new ClipTableModel(workspace_, this);
  table_->setModel(model_);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(22);
  table_->horizontalHeader()->setStretchLastSection(true);

  auto box = [this] {
    auto* b = new QComboBox(this);
    b->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    return b;
  };
  participant_ = box();
  hands_ = box();
  height_ = box();
  status_ = box();
  flag_ = box();
  annotator_ = box();
  disagreement_ = new QCheckBox(tr("disagreement only"), this);
  disagreement_->setToolTip(tr("clips whose annotators disagree and that are not adjudicated"));
  interrupted_ = new QCheckBox(this);
  interrupted_->setObjectName(QStringLiteral("showInterrupted"));
  interrupted_->setToolTip(
      tr("Takes that ended before they were complete (a Stop too soon, a device lost) are kept "
         "in the study but are not the annotator's work; shown here on demand"));
  count_ = new QLabel(this);
  info_ = new QLabel(this);
  info_->setWordWrap(true);
  edit_state_ = new QLabel(this);
  edit_state_->setWordWrap(true);
  hands_warning_ = new QLabel(this);
  hands_warning_->setObjectName(QStringLiteral("handsWarning"));
  hands_warning_->setStyleSheet(QStringLiteral("color: #b35900; font-weight: bold;"));
  hands_warning_->hide();
  keep_state_ = new QLabel(this);
  keep_state_->setWordWrap(true);
  keep_state_->hide();  // only while keeping fails
  me_label_ = new QLabel(this);
  auto* switch_annotator =
      button(tr("Switch…"), tr("Annotate under another name (your drafts are asked about)"), this);
  switch_annotator->setObjectName(QStringLiteral("switchAnnotator"));
  connect(switch_annotator, &QPushButton::clicked, this, &ClipsPage::askAnnotatorName);
  view_ = new SkeletonView(this);
  timeline_ = new Timeline(this);
  plot_ = new DistancePlot(this);
  plot_->setMinimumHeight(110);
  row_loader_ = new BackgroundTask(this);
  loader_ = new BackgroundTask(this);

  const QString any = tr("any");
  for (QComboBox* b : {participant_, hands_, height_, status_, flag_, annotator_}) b->addItem(any);
  for (const auto& h : HandCombination::all()) {
    const QString code = QString::fromStdString(h.code());
    hands_->addItem(code, code);
  }
  for (pairlab::Height h : {pairlab::Height::High, pairlab::Height::Middle, pairlab::Height::Low}) {
    const QString code = QString::fromStdString(height_code(h));
    height_->addItem(code, code);
  }
  status_->addItem(tr("not annotated"), QStringLiteral("-"));
  for (const char* s : {"undecided", "accepted", "rejected"}) status_->addItem(s, QString(s));
  flag_->addItem(tr("flagged"), QVariant::fromValue(~0u));
  for (auto [bit, name] : {std::pair{kFlagTrackingGlitch, "glitch"},
                           {kFlagOcclusion, "occlusion"},
                           {kFlagPersonsSwapped, "swapped"},
                           {kFlagIncomplete, "incomplete"},
                           {kFlagOther, "other"}}) {
    flag_->addItem(name, QVariant::fromValue(static_cast<unsigned>(bit)));
  }

  adjudicate_ =
      button(tr("Adjudicate D"), tr("Choose the annotators' version training uses (D)"), this);
  adjudicate_->setObjectName(QStringLiteral("adjudicate"));
  auto* filters = new QGridLayout;
  int cell = 0;
  for (auto [label, b] : {std::pair{tr("Participant"), participant_},
                          {tr("Hands"), hands_},
                          {tr("Height"), height_},
                          {tr("Status"), status_},
                          {tr("Flags"), flag_},
                          {tr("Annotator"), annotator_}}) {
    filters->addWidget(new QLabel(label, this), cell / 2, 2 * (cell % 2), Qt::AlignRight);
    filters->addWidget(b, cell / 2, 2 * (cell % 2) + 1);
    ++cell;
  }
  // The adjudicator's worklist and its action side by side.
  filters->addWidget(disagreement_, cell / 2 + 1, 0, 1, 3);
  filters->addWidget(adjudicate_, cell / 2 + 1, 3, Qt::AlignRight);
  filters->addWidget(interrupted_, cell / 2 + 2, 0, 1, 4);

  // Edit controls.
  auto* edits = new QGridLayout;
  edits->addWidget(new QLabel(tr("Hand of A"), this), 0, 0);
  edits->addWidget(new QLabel(tr("Hand of B"), this), 1, 0);
  int k = 0;
  for (auto [hand, text] : {std::pair{Hand::Left, "L"}, {Hand::Right, "R"}, {Hand::Both, "B"}}) {
    auto* a = button(text, tr("Hand of A (key %1)").arg(k + 1), this);
    auto* b = button(text, tr("Hand of B (key %1)").arg(k + 7), this);
    for (QPushButton* one : {a, b}) {
      one->setCheckable(true);
      one->setMaximumWidth(40);  // one letter: no need for a full button width
    }
    connect(a, &QPushButton::clicked, this, [this, hand] { setHandA(hand); });
    connect(b, &QPushButton::clicked, this, [this, hand] { setHandB(hand); });
    edits->addWidget(a, 0, 1 + k);
    edits->addWidget(b, 1, 1 + k);
    hand_a_buttons_.push_back(a);
    hand_b_buttons_.push_back(b);
    ++k;
  }
  // Flags sit beside the hands: the page must fit the window's smallest height.
  auto* flags_row = edits;
  int flag_cell = 0;
  for (auto [bit, text, key] : {std::tuple{kFlagTrackingGlitch, "glitch", "G"},
                                {kFlagOcclusion, "occlusion", "O"},
                                {kFlagPersonsSwapped, "swapped", "S"},
                                {kFlagIncomplete, "incomplete", "N"},
                                {kFlagOther, "other", "T"}}) {
    auto* f = button(text, tr("Quality flag (key %1)").arg(key), this);
    f->setCheckable(true);
    connect(f, &QPushButton::clicked, this, [this, bit] { toggleFlag(bit); });
    flags_row->addWidget(f, flag_cell / 3, 5 + flag_cell % 3);
    ++flag_cell;
    flag_buttons_.push_back(f);
  }
  // The actions: two compact rows under the hands and flags, their keys in their labels, so
  // the viewer keeps the page's height.
  auto* contact = button(tr("Contact C"), tr("Contact frame = current frame (C)"), this);
  auto* jump = button(tr("Suggested J"), tr("Jump to the suggested contact (J)"), this);
  auto* trim_start = button(tr("Trim ["), tr("First frame kept = current frame ([)"), this);
  auto* trim_end = button(tr("Trim ]"), tr("Last frame kept = current frame (])"), this);
  accept_ = button(tr("Accept A"), tr("Accept the take for training (A)"), this);
  reject_ = button(tr("Reject X"), tr("Reject the take (X)"), this);
  undo_ = button(tr("Undo"), tr("Undo the last edit (Ctrl+Z)"), this);
  redo_ = button(tr("Redo"), tr("Redo (Ctrl+Y)"), this);
  save_ = button(tr("Save"), tr("Save a new version (Ctrl+S)"), this);
  auto* save_next = button(tr("Save, next ⏎"), tr("Save and go to the next clip (Enter)"), this);
  save_next->setObjectName(QStringLiteral("saveAndNext"));
  accept_->setCheckable(true);
  reject_->setCheckable(true);
  auto* actions = new QGridLayout;
  actions->addWidget(contact, 0, 0);
  actions->addWidget(jump, 0, 1);
  actions->addWidget(trim_start, 0, 2);
  actions->addWidget(trim_end, 0, 3);
  actions->addWidget(save_, 0, 4);
  actions->addWidget(accept_, 1, 0);
  actions->addWidget(reject_, 1, 1);
  actions->addWidget(undo_, 1, 2);
  actions->addWidget(redo_, 1, 3);
  actions->addWidget(save_next, 1, 4);
  actions->setColumnStretch(5, 1);
  edits->setColumnStretch(8, 1);
  for (QPushButton* b : {contact, jump, trim_start, trim_end, accept_, reject_, undo_, redo_, save_,
                         save_next, adjudicate_})
    b->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Fixed);
  for (QPushButton* b : flag_buttons_) b->setSizePolicy(QSizePolicy::Maximum, QSizePolicy::Fixed);
  connect(save_next, &QPushButton::clicked, this, &ClipsPage::saveAndNext);
  connect(contact, &QPushButton::clicked, this, &ClipsPage::setContactHere);
  connect(jump, &QPushButton::clicked, this, &ClipsPage::jumpToSuggestedContact);
  connect(trim_start, &QPushButton::clicked, this, &ClipsPage::setTrimStartHere);
  connect(trim_end, &QPushButton::clicked, this, &ClipsPage::setTrimEndHere);
  connect(accept_, &QPushButton::clicked, this, [this] {
    const auto* d = draft();
    setAccepted(d && d->annotation().accepted == true ? std::nullopt : std::optional(true));
  });
  connect(reject_, &QPushButton::clicked, this, [this] {
    const auto* d = draft();
    setAccepted(d && d->annotation().accepted == false ? std::nullopt : std::optional(false));
  });
  connect(undo_, &QPushButton::clicked, this, &ClipsPage::undo);
  connect(redo_, &QPushButton::clicked, this, &ClipsPage::redo);
  connect(save_, &QPushButton::clicked, this, &ClipsPage::save);
  connect(adjudicate_, &QPushButton::clicked, this, &ClipsPage::adjudicateShown);

  // A little more than the Takes page's share: the suggestion column stays in view at 1280 px
  // beside the long take keys, and the viewer keeps its height.
  const ListDetailLayout columns = makeListDetailLayout(this, 44);
  columns.list->addLayout(filters);
  columns.list->addWidget(table_, 1);
  // Beside the count, not above the filters: the page must fit the window's smallest height.
  auto* who = new QHBoxLayout;
  who->addWidget(count_, 1);
  who->addWidget(me_label_);
  who->addWidget(switch_annotator);
  columns.list->addLayout(who);
  columns.list->addWidget(keep_state_);
  columns.detail->addWidget(info_);
  columns.detail->addWidget(view_, 3);
  columns.detail->addWidget(timeline_);
  columns.detail->addWidget(plot_, 1);
  edits->setColumnMinimumWidth(4, 12);
  columns.detail->addLayout(edits);
  columns.detail->addLayout(actions);
  columns.detail->addWidget(hands_warning_);
  columns.detail->addWidget(edit_state_);
  setFocusPolicy(Qt::StrongFocus);
  // The page's keys work while the list (or a filter) has the focus: the list keeps only what
  // moves in it (Up/Down, Page Up/Down), every other key is the page's.
  table_->installEventFilter(this);
  for (QComboBox* b : {participant_, hands_, height_, status_, flag_, annotator_})
    connect(b, &QComboBox::activated, table_, [this] { table_->setFocus(); });

  for (QComboBox* b : {participant_, hands_, height_, status_, flag_, annotator_})
    connect(b, &QComboBox::currentIndexChanged, this, &ClipsPage::applyFilter);
  connect(disagreement_, &QCheckBox::toggled, this, &ClipsPage::applyFilter);
  connect(interrupted_, &QCheckBox::toggled, this, &ClipsPage::applyFilter);
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          &ClipsPage::onCurrentRowChanged);
  connect(timeline_, &Timeline::frameChanged, this, &ClipsPage::showFrame);
  connect(plot_, &DistancePlot::contactDragged, this, &ClipsPage::setContact);
  connect(plot_, &DistancePlot::trimStartDragged, this,
          [this](int f) { edit([f](annotate::AnnotationDraft& d) { d.set_trim_start(f); }); });
  connect(plot_, &DistancePlot::trimEndDragged, this,
          [this](int f) { edit([f](annotate::AnnotationDraft& d) { d.set_trim_end(f); }); });
  for (BackgroundTask* task : {row_loader_, loader_}) {
    connect(task, &BackgroundTask::failed, this,
            [this](const QString& message) { showError(this, tr("Takes not loaded"), message); });
  }
  connect(loader_, &BackgroundTask::finished, this, [this] {
    if (wanted_take_ != attempted_take_) startLoad();
  });
  connect(row_loader_, &BackgroundTask::finished, this, [this] {
    if (rows_again_) loadRows();
  });
  setDocument(nullptr);
}

ClipsPage::~ClipsPage() {
  keeper_.reset();  // writes what is pending while the page is still whole
}

void ClipsPage::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  // Drafts not saved nor discarded stay in the file (a window closed without asking, a test):
  // the keeper writes what is pending before it goes, and they are offered on the next open.
  keeper_.reset();
  writer_.reset();
  document_ = document;
  ++document_generation_;
  workspace_ = annotate::ClipReviewWorkspace(rememberedAnnotator().toStdString());
  keep_state_->hide();
  if (document_) {
    keeper_ = std::make_unique<DraftKeeper>(document_->path());
    writer_ = std::make_unique<StudyWriter>(document_->path());
    connect(keeper_.get(), &DraftKeeper::failed, this, [this](const QString& message) {
      keep_state_->setText(tr("Unsaved edits are not kept in the study file: %1").arg(message));
      keep_state_->show();
    });
    connect(keeper_.get(), &DraftKeeper::kept, keep_state_, &QLabel::hide);
  }
  updateAnnotatorLabel();
  wanted_take_ = attempted_take_ = shown_take_ = 0;
  frames_.clear();
  suggested_contact_.reset();
  view_->clear();
  timeline_->setFrameCount(0, 30.0);
  plot_->setDistances({});
  info_->setText(document_ ? tr("Select a take.") : tr("No study open."));
  if (document_) {
    document_->setAnnotator(me());
    connect(document_, &StudyDocument::takesChanged, this, &ClipsPage::loadRows);
    view_->setFloorY(-document_->snapshot().info.sensor_height_m);
  }
  fillTable();
  showDraft();
  if (document_) loadRows();
}

void ClipsPage::loadRows() {
  if (!document_) return;
  // A take recorded meanwhile (its frame count, its status) must not stay as it was listed.
  if (row_loader_->running()) {
    rows_again_ = true;
    return;
  }
  rows_again_ = false;
  const auto path = document_->path();
  std::vector<Take> takes = document_->snapshot().takes;
  std::map<Id, std::string> codes;
  for (const auto& p : document_->snapshot().participants) codes[p.id] = p.code;
  row_loader_->run<LoadedRows>(
      [path, takes, codes](TaskContext&) {
        const Study study = Study::open(path);
        LoadedRows loaded;
        loaded.kept = study.kept_drafts();
        loaded.rows = annotate::read_clip_rows(study, takes, codes);
        return loaded;
      },
      [this](LoadedRows loaded) {
        if (rows_again_) return;  // stale: the next read follows
        workspace_.set_rows(std::move(loaded.rows), std::move(loaded.kept));
        fillTable();
        reloadShownIfStale();
        emit rowsLoaded();
        // After this callback has returned: the offer is a modal box.
        const unsigned generation = document_generation_;
        QTimer::singleShot(0, this, [this, generation] { offerKeptDrafts(generation); });
      });
}

void ClipsPage::reloadShownIfStale() {
  // The page reads the first clip as soon as takes are listed, also while that take is still
  // being recorded (0 frames, no suggestion): once the list says the take has more frames, or a
  // suggestion was stored since (Study > Suggest contacts), the shown clip is read again.
  const Row* row = workspace_.row(shown_take_);
  if (!row || wanted_take_ != shown_take_ || loader_->running()) return;
  const auto stored = row->current.find(kSuggestionAnnotator);
  const bool new_frames = row->take.frame_count != static_cast<int>(frames_.size());
  const bool new_suggestion =
      stored != row->current.end() && stored->second.contact_frame != suggested_contact_;
  if (!new_frames && !new_suggestion) return;
  attempted_take_ = 0;
  startLoad();
}

void ClipsPage::publishUnsaved() {
  if (!document_) return;
  const std::vector<Id> takes = workspace_.unsaved_takes();
  document_->setUnsavedTakes(std::set<Id>(takes.begin(), takes.end()));
}

void ClipsPage::fillTable() {
  const Id keep = shown_take_;
  {
    // The list's reset must not read as the user choosing another clip.
    const QSignalBlocker block(table_->selectionModel());
    model_->reset();
  }
  // Participants and annotators of the filters follow the study.
  const QVariant keep_participant = participant_->currentData();
  const QVariant keep_annotator = annotator_->currentData();
  {
    const QSignalBlocker b1(participant_);
    const QSignalBlocker b2(annotator_);
    while (participant_->count() > 1) participant_->removeItem(1);
    while (annotator_->count() > 1) annotator_->removeItem(1);
    if (document_) {
      for (const auto& p : document_->snapshot().participants)
        participant_->addItem(QString::fromStdString(p.code), QVariant::fromValue(p.id));
    }
    for (const auto& name : workspace_.annotators())
      annotator_->addItem(QString::fromStdString(name), QString::fromStdString(name));
    participant_->setCurrentIndex(std::max(0, participant_->findData(keep_participant)));
    annotator_->setCurrentIndex(std::max(0, annotator_->findData(keep_annotator)));
  }
  applyFilter();
  table_->resizeColumnsToContents();
  if (keep != 0) {
    keepCurrent(keep);
  } else if (visibleRows() > 0) {
    for (int r = 0; r < model_->rowCount(); ++r) {
      if (!table_->isRowHidden(r)) {
        table_->selectRow(r);
        break;
      }
    }
  }
}

void ClipsPage::applyFilter() {
  annotate::ClipFilter filter;
  if (const QVariant v = participant_->currentData(); v.isValid())
    filter.participant = v.toLongLong();
  if (const QVariant v = hands_->currentData(); v.isValid())
    filter.hands = v.toString().toStdString();
  if (const QVariant v = height_->currentData(); v.isValid())
    filter.height = v.toString().toStdString();
  if (const QVariant v = status_->currentData(); v.isValid())
    filter.status = v.toString().toStdString();
  if (const QVariant v = flag_->currentData(); v.isValid()) filter.flags = v.toUInt();
  if (const QVariant v = annotator_->currentData(); v.isValid())
    filter.annotator = v.toString().toStdString();
  filter.disagreement_only = disagreement_->isChecked();
  filter.show_interrupted = interrupted_->isChecked();
  const auto& rows = workspace_.rows();
  for (int r = 0; r < model_->rowCount() && r < static_cast<int>(rows.size()); ++r)
    table_->setRowHidden(r, !workspace_.visible(rows[r], filter));
  const int interrupted = workspace_.interrupted_takes();
  interrupted_->setText(interrupted_->isChecked()
                            ? tr("show interrupted takes (%1 shown)").arg(interrupted)
                            : tr("show interrupted takes (%1 hidden)").arg(interrupted));
  count_->setText(tr("%1 of %2 takes").arg(visibleRows()).arg(rows.size()));
}

int ClipsPage::visibleRows() const {
  int n = 0;
  for (int r = 0; r < model_->rowCount(); ++r) n += table_->isRowHidden(r) ? 0 : 1;
  return n;
}

bool ClipsPage::selectTake(Id take_id) {
  if (const int r = model_->rowOf(take_id); r >= 0) {
    if (table_->isRowHidden(r)) {
      for (QComboBox* b : {participant_, hands_, height_, status_, flag_, annotator_})
        b->setCurrentIndex(0);
      disagreement_->setChecked(false);
      if (workspace_.row(take_id)->take.status == TakeStatus::Interrupted)
        interrupted_->setChecked(true);
    }
    table_->selectRow(r);
    table_->setCurrentIndex(model_->index(r, 0));
    return true;
  }
  return false;
}

void ClipsPage::keepCurrent(Id take_id) {
  const int r = model_->rowOf(take_id);
  if (r < 0) return;
  if (!table_->isRowHidden(r)) {
    table_->selectRow(r);
    table_->setCurrentIndex(model_->index(r, 0));
    return;
  }
  // The edit took the clip out of the filtered list (annotated, settled): the filters stay,
  // the clip stays shown, and Down goes on to the next one in the list.
  const QSignalBlocker block(table_->selectionModel());
  table_->clearSelection();
  table_->selectionModel()->setCurrentIndex(model_->index(r, 0), QItemSelectionModel::NoUpdate);
}

bool ClipsPage::loading() const {
  return loader_->running() || row_loader_->running() || rows_again_;
}

void ClipsPage::onCurrentRowChanged() {
  const Id take = model_->takeAt(table_->currentIndex().row());
  if (take == 0) return;
  wanted_take_ = take;
  if (!loader_->running() && wanted_take_ != shown_take_) startLoad();
}

void ClipsPage::startLoad() {
  if (!document_ || wanted_take_ == 0) return;
  const Id take_id = wanted_take_;
  attempted_take_ = take_id;
  const auto path = document_->path();
  const Row* row = workspace_.row(take_id);
  const std::string layout = row ? row->take.layout : "kinect_v2";
  loader_->run<LoadedTake>(
      [path, take_id, layout](TaskContext&) {
        const Study study = Study::open(path);
        LoadedTake loaded;
        loaded.take_id = take_id;
        loaded.frames = study.frames(take_id);
        // The plot shows the suggestion's cleaned distance; computing it here keeps the GUI free.
        const auto s = annotate::suggest(layout_by_name(layout), loaded.frames);
        loaded.distance_m = s.distance_m;
        if (auto stored = study.current_annotation(take_id, kSuggestionAnnotator)) {
          loaded.suggested_contact = stored->contact_frame;
        } else if (s.contact) {
          loaded.suggested_contact = s.contact->frame;
        }
        return loaded;
      },
      [this](LoadedTake loaded) {
        if (!document_ || loaded.take_id != wanted_take_) return;
        const Row* row = workspace_.row(loaded.take_id);
        if (!row) return;
        shown_take_ = loaded.take_id;
        frames_ = std::move(loaded.frames);
        suggested_contact_ = loaded.suggested_contact;
        view_->setSkeletonLayout(layout_by_name(row->take.layout));
        timeline_->setFrameCount(static_cast<int>(frames_.size()), row->take.fps);
        plot_->setDistances(std::move(loaded.distance_m));
        plot_->setSuggestedContact(suggested_contact_);
        ensureShownDraft();
        info_->setText(tr("%1   %2   %3 frames")
                           .arg(QString::fromStdString(row->take.key), QString::fromStdString(row->persons))
                           .arg(frames_.size()));
        // Open where the work is: the draft's contact (the annotator's own, else the
        // suggestion's), else the suggested contact, else the first frame.
        const auto* d = draft();
        const int open_at = d && d->annotation().contact_frame ? *d->annotation().contact_frame
                                                               : suggested_contact_.value_or(0);
        timeline_->setFrame(
            std::clamp(open_at, 0, std::max(0, static_cast<int>(frames_.size()) - 1)));
        showFrame(timeline_->frame());
        showDraft();
        emit takeShown(shown_take_);
      });
}

void ClipsPage::showFrame(int frame) {
  if (frame < 0 || frame >= static_cast<int>(frames_.size())) return;
  view_->setPersons(frames_[frame].a, frames_[frame].b);
  plot_->setCurrentFrame(frame);
}

const annotate::AnnotationDraft* ClipsPage::draft() const {
  return draftOf(shown_take_);
}

const annotate::AnnotationDraft* ClipsPage::draftOf(Id take_id) const {
  return workspace_.draft(take_id);
}

bool ClipsPage::hasUnsavedDraft(Id take_id) const {
  return workspace_.has_unsaved(take_id);
}

int ClipsPage::unsavedDrafts() const {
  return static_cast<int>(workspace_.unsaved_takes().size());
}

QString ClipsPage::takeKey(Id take_id) const {
  const Row* row = workspace_.row(take_id);
  return row ? QString::fromStdString(row->take.key) : QString::number(take_id);
}

void ClipsPage::ensureShownDraft() {
  workspace_.ensure_draft(shown_take_);
}

annotate::AnnotationDraft* ClipsPage::editableDraft() {
  if (!workspace_.draft(shown_take_)) return nullptr;
  if (workspace_.annotator().empty()) {
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Annotator"), tr("Your name:"),
                                               QLineEdit::Normal, QString(), &ok)
                             .trimmed();
    if (!ok || name.isEmpty()) return nullptr;
    // Nothing can be unsaved without a name, so this asks nothing: every draft starts again
    // from this annotator's saved version, and the edit applies to that.
    if (!switchAnnotator(name)) return nullptr;
  }
  return workspace_.editable_draft(shown_take_);
}

bool ClipsPage::refuseWhileWriting() {
  if (!writer_ || !writer_->busy()) return false;
  edit_state_->setText(tr("Still saving to the study (it is busy); try again in a moment."));
  return true;
}

void ClipsPage::edit(const std::function<void(annotate::AnnotationDraft&)>& change) {
  if (refuseWhileWriting()) return;
  if (auto* d = editableDraft()) {
    change(*d);
    draftChanged(shown_take_);
  }
  showDraft();
}

void ClipsPage::draftChanged(Id take_id) {
  const auto* d = draftOf(take_id);
  if (d && keeper_ && !workspace_.annotator().empty()) {
    keeper_->keep(take_id, workspace_.annotator(),
                  d->dirty() ? std::optional<KeptDraft>(d->kept()) : std::nullopt);
  }
  updateMarker(take_id);
  publishUnsaved();
}

void ClipsPage::updateMarker(Id take_id) {
  model_->takeChanged(take_id);
}

void ClipsPage::updateAnnotatorLabel() {
  me_label_->setText(me().isEmpty() ? tr("Annotator: (asked at the first edit)")
                                    : tr("Annotator: %1").arg(me()));
}

void ClipsPage::askAnnotatorName() {
  bool ok = false;
  const QString name =
      QInputDialog::getText(this, tr("Annotator"), tr("Your name:"), QLineEdit::Normal, me(), &ok)
          .trimmed();
  if (ok && !name.isEmpty()) switchAnnotator(name);
}

bool ClipsPage::switchAnnotator(const QString& name) {
  if (name == me()) return true;
  if (refuseWhileWriting()) return false;
  if (!maybeSave()) return false;
  workspace_.switch_annotator(name.toStdString());
  setRememberedAnnotator(name);
  if (document_) document_->setAnnotator(name);
  updateAnnotatorLabel();
  ensureShownDraft();
  fillTable();
  showDraft();
  // Reads this annotator's kept drafts again and offers them.
  loadRows();
  return true;
}

void ClipsPage::showDraft() {
  const auto* d = draft();
  const bool has = d != nullptr;
  for (QPushButton* b : hand_a_buttons_) b->setEnabled(has);
  for (QPushButton* b : hand_b_buttons_) b->setEnabled(has);
  for (QPushButton* b : flag_buttons_) b->setEnabled(has);
  for (QPushButton* b : {accept_, reject_}) b->setEnabled(has);
  adjudicate_->setEnabled(workspace_.can_adjudicate(shown_take_));
  undo_->setEnabled(has && d->can_undo());
  redo_->setEnabled(has && d->can_redo());
  save_->setEnabled(has && d->dirty());
  hands_warning_->hide();
  if (!has) {
    edit_state_->clear();
    plot_->setContact(std::nullopt);
    plot_->setTrim(std::nullopt, std::nullopt);
    return;
  }
  const Annotation& a = d->annotation();
  if (const auto differ = workspace_.hands_warning(shown_take_)) {
    hands_warning_->setText(
        tr("⚠ Hands %1: check the hands, or the take was performed otherwise than planned.")
            .arg(QString::fromStdString(*differ)));
    hands_warning_->show();
  }
  const Hand hands[] = {Hand::Left, Hand::Right, Hand::Both};
  for (int i = 0; i < 3; ++i) {
    hand_a_buttons_[i]->setChecked(a.hand_a == hands[i]);
    hand_b_buttons_[i]->setChecked(a.hand_b == hands[i]);
  }
  const unsigned bits[] = {kFlagTrackingGlitch, kFlagOcclusion, kFlagPersonsSwapped,
                           kFlagIncomplete, kFlagOther};
  for (int i = 0; i < 5; ++i) flag_buttons_[i]->setChecked((a.flags & bits[i]) != 0);
  accept_->setChecked(a.accepted == true);
  reject_->setChecked(a.accepted == false);
  plot_->setContact(a.contact_frame);
  plot_->setTrim(a.trim_start, a.trim_end);
  std::vector<TimelineMarker> markers;
  if (suggested_contact_)
    markers.push_back({*suggested_contact_, QColor(120, 120, 120), tr("contact (suggested)")});
  if (a.contact_frame) markers.push_back({*a.contact_frame, QColor(214, 39, 40), tr("contact")});
  if (a.trim_start) markers.push_back({*a.trim_start, QColor(44, 160, 44), tr("trim start")});
  if (a.trim_end) markers.push_back({*a.trim_end, QColor(44, 160, 44), tr("trim end")});
  timeline_->setMarkers(markers);
  const QString who = a.annotator.empty() ? tr("(name asked at the first edit)")
                                          : QString::fromStdString(a.annotator);
  edit_state_->setText(tr("%1: contact %2, hands %3%4, trim %5:%6%7")
                           .arg(who, frameText(a.contact_frame),
                                a.hand_a ? QString(hand_code(*a.hand_a)) : QString("-"),
                                a.hand_b ? QString(hand_code(*a.hand_b)) : QString("-"),
                                frameText(a.trim_start), frameText(a.trim_end),
                                d->dirty() ? tr("  (not saved)") : QString()));
}

void ClipsPage::setContact(int frame) {
  edit([frame](annotate::AnnotationDraft& d) { d.set_contact(frame); });
}

void ClipsPage::setContactHere() {
  setContact(timeline_->frame());
}

void ClipsPage::jumpToSuggestedContact() {
  if (suggested_contact_) timeline_->setFrame(*suggested_contact_);
}

void ClipsPage::setHandA(Hand hand) {
  edit([hand](annotate::AnnotationDraft& d) { d.set_hand_a(hand); });
}

void ClipsPage::setHandB(Hand hand) {
  edit([hand](annotate::AnnotationDraft& d) { d.set_hand_b(hand); });
}

void ClipsPage::toggleFlag(QualityFlag flag) {
  edit([flag](annotate::AnnotationDraft& d) { d.toggle_flag(flag); });
}

void ClipsPage::setTrimStartHere() {
  const int f = timeline_->frame();
  edit([f](annotate::AnnotationDraft& d) { d.set_trim_start(f); });
}

void ClipsPage::setTrimEndHere() {
  const int f = timeline_->frame();
  edit([f](annotate::AnnotationDraft& d) { d.set_trim_end(f); });
}

void ClipsPage::setAccepted(std::optional<bool> accepted) {
  edit([accepted](annotate::AnnotationDraft& d) { d.set_accepted(accepted); });
}

void ClipsPage::undo() {
  if (refuseWhileWriting()) return;
  if (auto* d = workspace_.editable_draft(shown_take_)) {
    d->undo();
    draftChanged(shown_take_);
  }
  showDraft();
}

void ClipsPage::redo() {
  if (refuseWhileWriting()) return;
  if (auto* d = workspace_.editable_draft(shown_take_)) {
    d->redo();
    draftChanged(shown_take_);
  }
  showDraft();
}

bool ClipsPage::save() {
  // Without a name this asks it; the draft then starts from that annotator's version.
  if (!editableDraft()) return false;
  return saveTake(shown_take_);
}

bool ClipsPage::saveTake(Id take_id) {
  const annotate::AnnotationDraft* d = workspace_.draft(take_id);
  if (!d || !document_ || workspace_.annotator().empty()) return false;
  if (!d->dirty()) {
    // Saving an unchanged draft would only repeat (or, from the suggestion, invent) a version.
    if (take_id == shown_take_) edit_state_->setText(edit_state_->text() + tr("  (no changes)"));
    return true;
  }
  if (refuseWhileWriting()) return false;
  // The save discards the kept draft in its own transaction; a keep still on its way must
  // neither outrun it nor bring the draft back after it.
  keeper_->settleAnswering();
  keeper_->forget(take_id, workspace_.annotator());
  // The worker saves a copy; edits wait meanwhile (refuseWhileWriting), so the copy is the draft.
  std::optional<Written> written;
  try {
    written = writer_->write<Written>([draft = *d](Study& study) mutable {
      draft.save(study);
      std::vector<Annotation> history = study.annotation_history(draft.take().id);
      return Written{std::move(draft), std::move(history)};
    });
  } catch (const annotate::DraftConflict& conflict) {
    return resolveConflict(take_id, conflict);
  } catch (const std::exception& e) {
    draftChanged(take_id);
    showError(this, tr("Annotation not saved"), QString::fromUtf8(e.what()));
    return false;
  }
  workspace_.replace_draft(take_id, std::move(*written->draft));
  workspace_.set_history(take_id, written->history);
  fillTable();
  showDraft();
  publishUnsaved();
  document_->reloadReviews();
  emit saved(take_id);
  return true;
}

bool ClipsPage::resolveConflict(Id take_id, const annotate::DraftConflict& conflict) {
  annotate::AnnotationDraft& d = *workspace_.editable_draft(take_id);
  QMessageBox box(QMessageBox::Warning, tr("Saved elsewhere meanwhile"),
                  QString::fromUtf8(conflict.what()), QMessageBox::NoButton, this);
  box.setObjectName(QStringLiteral("draftConflictBox"));
  QString details = tr("Yours (not saved): %1").arg(annotationText(d.annotation()));
  if (conflict.current()) {
    details = tr("Saved: %1\n%2").arg(annotationText(*conflict.current()), details);
    box.addButton(QMessageBox::Save)->setText(tr("Save mine after it"));
    box.addButton(QMessageBox::Discard)->setText(tr("Use the saved one"));
  }
  box.setInformativeText(details);
  box.addButton(QMessageBox::Cancel);
  box.setDefaultButton(QMessageBox::Cancel);
  const int answer = box.exec();
  if (answer == QMessageBox::Save && conflict.current()) {
    // The user has seen the other version; theirs stays in the history before this one.
    d.rebase(*conflict.current());
    return saveTake(take_id);
  }
  if (answer == QMessageBox::Discard && conflict.current()) {
    if (refuseWhileWriting()) return false;
    keeper_->settleAnswering();
    keeper_->forget(take_id, workspace_.annotator());
    std::vector<Annotation> history;
    try {
      history = writer_->write<std::vector<Annotation>>(
          [take_id, me = workspace_.annotator()](Study& study) {
            study.discard_draft(take_id, me);
            return study.annotation_history(take_id);
          });
    } catch (const std::exception& e) {
      showError(this, tr("Draft not discarded"), QString::fromUtf8(e.what()));
      return false;
    }
    workspace_.set_history(take_id, history);
    workspace_.restart_draft(take_id);
    fillTable();
    showDraft();
    return true;
  }
  // Cancel: the draft stays as it was, and kept.
  draftChanged(take_id);
  return false;
}

void ClipsPage::adjudicateShown() {
  const Row* row = workspace_.row(shown_take_);
  if (!row || !document_ || !adjudicate_->isEnabled()) return;
  const Id take_id = row->take.id;
  const QString key = QString::fromStdString(row->take.key);
  if (hasUnsavedDraft(take_id)) {
    // The adjudication becomes the adjudicator's current version; an unsaved draft of the same
    // take would then be based on a version that is no longer the current one.
    edit_state_->setText(tr("Save or undo your edits of %1 before adjudicating it.").arg(key));
    return;
  }
  constexpr int kAnyLength = 10000000;  // the take's length is not known yet
  AdjudicationDialog dialog(key, row->current,
                            row->take.frame_count > 0 ? row->take.frame_count : kAnyLength, me(),
                            this);
  if (dialog.exec() != QDialog::Accepted) return;
  const std::optional<Annotation> chosen = dialog.chosen();
  if (!chosen || refuseWhileWriting()) return;
  std::vector<Annotation> history;
  try {
    history = writer_->write<std::vector<Annotation>>(
        [chosen = *chosen, adjudicator = dialog.adjudicator().toStdString()](Study& study) {
          annotate::adjudicate(study, chosen, adjudicator);
          return study.annotation_history(chosen.take_id);
        });
  } catch (const std::exception& e) {
    showError(this, tr("Adjudication not saved"), QString::fromUtf8(e.what()));
    return;
  }
  workspace_.set_history(take_id, history);
  // The draft starts again from the version that now speaks for the take.
  workspace_.restart_draft(take_id);
  fillTable();
  showDraft();
  publishUnsaved();
  document_->reloadReviews();
  emit saved(take_id);
  // On the worklist ("disagreement only") the next disagreement comes up, as after Enter.
  if (disagreement_->isChecked()) nextClip();
}

bool ClipsPage::saveAll() {
  for (Id take : workspace_.unsaved_takes()) {
    if (!saveTake(take)) return false;
  }
  return true;
}

void ClipsPage::discardAll() {
  const std::vector<Id> takes = workspace_.unsaved_takes();
  const std::string me = workspace_.annotator();
  if (keeper_) keeper_->settleAnswering();
  for (Id take : takes) {
    if (keeper_) keeper_->forget(take, me);
  }
  if (document_ && !takes.empty()) {
    try {
      writer_->write([takes, me](Study& study) {
        study.transaction([&] {
          for (Id take : takes) study.discard_draft(take, me);
        });
      });
    } catch (const std::exception& e) {
      showError(this, tr("Drafts not discarded"), QString::fromUtf8(e.what()));
    }
  }
  workspace_.drop_unsaved();
  ensureShownDraft();
  fillTable();
  showDraft();
  publishUnsaved();
}

bool ClipsPage::maybeSave() {
  const std::vector<Id> takes = workspace_.unsaved_takes();
  if (takes.empty()) return true;
  // Closing now would ask about a draft whose save is still on its way.
  if (refuseWhileWriting()) return false;
  QStringList keys;
  for (Id take : takes) keys << takeKey(take);
  QMessageBox box(QMessageBox::Question, tr("Unsaved annotations"),
                  tr("Edits by %1 not saved yet in %2 %3: %4")
                      .arg(me())
                      .arg(takes.size())
                      .arg(takes.size() == 1 ? tr("take") : tr("takes"), keyList(keys)),
                  QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
  box.setObjectName(QStringLiteral("unsavedDraftsBox"));
  box.setInformativeText(tr("Save them as new versions, or discard the edits?"));
  box.setDefaultButton(QMessageBox::Save);
  switch (box.exec()) {
    case QMessageBox::Save:
      return saveAll();
    case QMessageBox::Discard:
      discardAll();
      return true;
    default:
      return false;
  }
}

void ClipsPage::offerKeptDrafts(unsigned generation) {
  if (generation != document_generation_ || !document_) return;
  if (writer_->busy()) {
    // Not a modal box inside a save: offered once the save has ended.
    connect(
        writer_.get(), &StudyWriter::busyChanged, this,
        [this, generation] { offerKeptDrafts(generation); }, Qt::SingleShotConnection);
    return;
  }
  // Once per study and annotator, marked before the box: rows may load again while it is open.
  const std::vector<KeptDraft> mine = workspace_.drafts_to_offer();
  if (mine.empty()) return;
  const std::string who = workspace_.annotator();
  QString latest;
  QStringList keys;
  for (const KeptDraft& k : mine) {
    latest = std::max(latest, QString::fromStdString(k.kept_at));
    keys << takeKey(k.annotation.take_id);
  }
  const QDateTime when = QDateTime::fromString(latest, Qt::ISODateWithMs);
  QMessageBox box(
      QMessageBox::Question, tr("Unsaved annotations"),
      tr("Restore %1 unsaved %2 of %3 from %4?")
          .arg(mine.size())
          .arg(mine.size() == 1 ? tr("draft") : tr("drafts"), me(),
               when.isValid() ? when.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm"))
                              : latest),
      QMessageBox::NoButton, this);
  box.setObjectName(QStringLiteral("restoreDraftsBox"));
  box.setInformativeText(
      tr("The studio stopped before they were saved or discarded. Takes: %1").arg(keyList(keys)));
  QPushButton* restore = box.addButton(QMessageBox::Yes);
  restore->setText(tr("Restore"));
  box.addButton(QMessageBox::Discard);
  box.setDefaultButton(restore);
  box.setEscapeButton(restore);  // closing the box must not throw work away
  const int answer = box.exec();
  if (generation != document_generation_ || !document_) return;
  if (answer == QMessageBox::Discard) {
    if (refuseWhileWriting()) return;
    keeper_->settleAnswering();
    for (const KeptDraft& k : mine) keeper_->forget(k.annotation.take_id, who);
    try {
      writer_->write([mine, who](Study& study) {
        study.transaction([&] {
          for (const KeptDraft& k : mine) study.discard_draft(k.annotation.take_id, who);
        });
      });
    } catch (const std::exception& e) {
      showError(this, tr("Drafts not discarded"), QString::fromUtf8(e.what()));
    }
    return;
  }
  // Not over a take edited while the box was open.
  for (Id take : workspace_.restore(mine))
    draftChanged(take);  // one equal to the saved version is removed from the file
  fillTable();
  showDraft();
}

bool ClipsPage::moveClip(int delta) {
  const int from = table_->currentIndex().row();
  for (int r = from + delta; r >= 0 && r < model_->rowCount(); r += delta) {
    if (table_->isRowHidden(r)) continue;
    table_->selectRow(r);
    table_->setCurrentIndex(model_->index(r, 0));
    return true;
  }
  return false;
}

bool ClipsPage::nextClip() {
  return moveClip(1);
}

bool ClipsPage::previousClip() {
  return moveClip(-1);
}

bool ClipsPage::saveAndNext() {
  if (!save()) return false;
  nextClip();
  return true;
}

void ClipsPage::showEvent(QShowEvent* event) {
  Page::showEvent(event);
  if (event->spontaneous()) return;  // the window came back: the focus is where it was
  QWidget* focus = QApplication::focusWidget();
  if (!focus || !isAncestorOf(focus)) table_->setFocus(Qt::OtherFocusReason);
}

void ClipsPage::openTake(Id take_id) {
  selectTake(take_id);
  table_->setFocus();
}

bool ClipsPage::eventFilter(QObject* watched, QEvent* event) {
  if (watched == table_ && event->type() == QEvent::KeyPress) {
    auto* key = static_cast<QKeyEvent*>(event);
    switch (key->key()) {
      case Qt::Key_Up:
      case Qt::Key_Down:
      case Qt::Key_PageUp:
      case Qt::Key_PageDown:
      case Qt::Key_Tab:
      case Qt::Key_Backtab:
        break;  // the list's own
      default:
        keyPressEvent(key);
        return true;
    }
  }
  return Page::eventFilter(watched, event);
}

void ClipsPage::keyPressEvent(QKeyEvent* event) {
  const auto mods = event->modifiers();
  if (event->key() == Qt::Key_Down && !(mods & Qt::ControlModifier)) {
    nextClip();
    return;
  }
  if (event->key() == Qt::Key_Up && !(mods & Qt::ControlModifier)) {
    previousClip();
    return;
  }
  if (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter) {
    saveAndNext();
    return;
  }
  const bool ctrl = mods & Qt::ControlModifier;
  if (ctrl && event->key() == Qt::Key_Z) {
    (mods & Qt::ShiftModifier) ? redo() : undo();
    return;
  }
  if (ctrl && event->key() == Qt::Key_Y) return redo();
  if (ctrl && event->key() == Qt::Key_S) {
    save();
    return;
  }
  switch (event->key()) {
    case Qt::Key_J:
      return jumpToSuggestedContact();
    case Qt::Key_C:
      return setContactHere();
    case Qt::Key_1:
      return setHandA(Hand::Left);
    case Qt::Key_2:
      return setHandA(Hand::Right);
    case Qt::Key_3:
      return setHandA(Hand::Both);
    case Qt::Key_7:
      return setHandB(Hand::Left);
    case Qt::Key_8:
      return setHandB(Hand::Right);
    case Qt::Key_9:
      return setHandB(Hand::Both);
    case Qt::Key_BracketLeft:
      return setTrimStartHere();
    case Qt::Key_BracketRight:
      return setTrimEndHere();
    case Qt::Key_G:
      return toggleFlag(kFlagTrackingGlitch);
    case Qt::Key_O:
      return toggleFlag(kFlagOcclusion);
    case Qt::Key_S:
      return toggleFlag(kFlagPersonsSwapped);
    case Qt::Key_N:
      return toggleFlag(kFlagIncomplete);
    case Qt::Key_T:
      return toggleFlag(kFlagOther);
    case Qt::Key_A:
      return setAccepted(true);
    case Qt::Key_X:
      return setAccepted(false);
    case Qt::Key_D:
      return adjudicateShown();
    default:
      break;
  }
  if (!timeline_->handleKey(event->key(), mods)) Page::keyPressEvent(event);
}

}  // namespace pairlab::studio
