#include "app/studio/clips_page.h"

#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>
#include <set>

#include "annotate/agreement.h"
#include "annotate/records.h"
#include "annotate/suggest.h"
#include "app/studio/background_task.h"
#include "app/studio/distance_plot.h"
#include "app/studio/list_detail_layout.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_document.h"
#include "app/studio/timeline.h"

namespace pairlab::studio {

struct ClipsPage::Row {
  Take take;
  QString persons;
  std::map<std::string, Annotation> current;  // per annotator, latest version
  std::optional<Annotation> adjudicated;
  bool disagreement = false;
};

struct ClipsPage::LoadedTake {
  Id take_id = 0;
  std::vector<Frame> frames;
  std::vector<double> distance_m;
  std::optional<int> suggested_contact;
};

namespace {

QString session_annotator_name;

constexpr int kTakeIdRole = Qt::UserRole + 1;

QString frameText(const std::optional<int>& f) {
  return f ? QString::number(*f) : QString("-");
}

bool isPerson(const std::string& annotator) {
  return annotator != kSimulatorAnnotator && annotator != kSuggestionAnnotator;
}

// People who annotated the take disagree (contact beyond +-2 frames or hands).
bool peopleDisagree(const std::map<std::string, Annotation>& current) {
  std::vector<annotate::AnnotationPair> pairs;
  std::vector<const Annotation*> people;
  for (const auto& [name, a] : current) {
    if (isPerson(name) && !a.adjudicated) people.push_back(&a);
  }
  for (std::size_t i = 0; i < people.size(); ++i) {
    for (std::size_t k = i + 1; k < people.size(); ++k) {
      pairs.push_back({Take{}, *people[i], *people[k]});
    }
  }
  return !annotate::agreement(pairs).disagreements.empty();
}

QPushButton* button(const QString& text, const QString& tip, QWidget* parent) {
  auto* b = new QPushButton(text, parent);
  b->setToolTip(tip);
  b->setFocusPolicy(Qt::NoFocus);  // keys stay with the page
  return b;
}

}  // namespace

QString ClipsPage::sessionAnnotator() {
  return session_annotator_name;
}
void ClipsPage::setSessionAnnotator(const QString& name) {
  session_annotator_name = name;
}

ClipsPage::ClipsPage(QWidget* parent) : Page(parent) {
  table_ = new QTableWidget(0, Count, this);
  table_->setHorizontalHeaderLabels({tr("take"), tr("persons"), tr("hands"), tr("height"),
                                     tr("suggested"), tr("annotated"), tr("status"), tr("flags"),
                                     tr("disagree")});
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
  count_ = new QLabel(this);
  info_ = new QLabel(this);
  info_->setWordWrap(true);
  edit_state_ = new QLabel(this);
  edit_state_->setWordWrap(true);
  view_ = new SkeletonView(this);
  timeline_ = new Timeline(this);
  plot_ = new DistancePlot(this);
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
  for (const char* s : {"undecided", "accepted", "rejected"}) status_->addItem(s, QString(s));
  flag_->addItem(tr("flagged"), QVariant::fromValue(~0u));
  for (auto [bit, name] : {std::pair{kFlagTrackingGlitch, "glitch"},
                           {kFlagOcclusion, "occlusion"},
                           {kFlagPersonsSwapped, "swapped"},
                           {kFlagIncomplete, "incomplete"},
                           {kFlagOther, "other"}}) {
    flag_->addItem(name, QVariant::fromValue(static_cast<unsigned>(bit)));
  }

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
  filters->addWidget(disagreement_, cell / 2 + 1, 0, 1, 4);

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
  auto* actions = new QGridLayout;
  auto* contact = button(tr("Contact"), tr("Contact frame = current frame (C)"), this);
  auto* jump = button(tr("Suggested"), tr("Jump to the suggested contact (J)"), this);
  auto* trim_start = button(tr("Trim ["), tr("First frame kept = current frame ([)"), this);
  auto* trim_end = button(tr("Trim ]"), tr("Last frame kept = current frame (])"), this);
  accept_ = button(tr("Accept"), tr("Accept the take for training (A)"), this);
  reject_ = button(tr("Reject"), tr("Reject the take (X)"), this);
  undo_ = button(tr("Undo"), tr("Undo the last edit (Ctrl+Z)"), this);
  redo_ = button(tr("Redo"), tr("Redo (Ctrl+Y)"), this);
  save_ = button(tr("Save"), tr("Save a new version (Ctrl+S)"), this);
  accept_->setCheckable(true);
  reject_->setCheckable(true);
  for (QPushButton* b :
       {contact, jump, trim_start, trim_end, accept_, reject_, undo_, redo_, save_})
    actions->addWidget(b);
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

  const ListDetailLayout columns = makeListDetailLayout(this);
  columns.list->addLayout(filters);
  columns.list->addWidget(table_, 1);
  columns.list->addWidget(count_);
  columns.detail->addWidget(info_);
  columns.detail->addWidget(view_, 3);
  columns.detail->addWidget(timeline_);
  columns.detail->addWidget(plot_, 1);
  edits->setColumnMinimumWidth(4, 12);
  columns.detail->addLayout(edits);
  columns.detail->addLayout(actions);
  columns.detail->addWidget(edit_state_);
  setFocusPolicy(Qt::StrongFocus);

  for (QComboBox* b : {participant_, hands_, height_, status_, flag_, annotator_})
    connect(b, &QComboBox::currentIndexChanged, this, &ClipsPage::applyFilter);
  connect(disagreement_, &QCheckBox::toggled, this, &ClipsPage::applyFilter);
  connect(table_, &QTableWidget::currentCellChanged, this, &ClipsPage::onCurrentRowChanged);
  connect(timeline_, &Timeline::frameChanged, this, &ClipsPage::showFrame);
  connect(plot_, &DistancePlot::contactDragged, this, &ClipsPage::setContact);
  connect(plot_, &DistancePlot::trimStartDragged, this, [this](int f) {
    if (auto* d = editableDraft()) d->set_trim_start(f);
    showDraft();
  });
  connect(plot_, &DistancePlot::trimEndDragged, this, [this](int f) {
    if (auto* d = editableDraft()) d->set_trim_end(f);
    showDraft();
  });
  for (BackgroundTask* task : {row_loader_, loader_}) {
    connect(task, &BackgroundTask::failed, this,
            [this](const QString& message) { showError(this, tr("Takes not loaded"), message); });
  }
  connect(loader_, &BackgroundTask::finished, this, [this] {
    if (wanted_take_ != attempted_take_) startLoad();
  });
  setDocument(nullptr);
}

ClipsPage::~ClipsPage() = default;

void ClipsPage::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  rows_.clear();
  drafts_.clear();
  wanted_take_ = attempted_take_ = shown_take_ = 0;
  frames_.clear();
  suggested_contact_.reset();
  view_->clear();
  timeline_->setFrameCount(0, 30.0);
  plot_->setDistances({});
  info_->setText(document_ ? tr("Select a take.") : tr("No study open."));
  if (document_) {
    connect(document_, &StudyDocument::takesChanged, this, &ClipsPage::loadRows);
    view_->setFloorY(-document_->snapshot().info.sensor_height_m);
  }
  fillTable();
  showDraft();
  if (document_) loadRows();
}

void ClipsPage::loadRows() {
  if (!document_) return;
  const auto path = document_->path();
  std::vector<Take> takes = document_->snapshot().takes;
  std::map<Id, QString> codes;
  for (const auto& p : document_->snapshot().participants)
    codes[p.id] = QString::fromStdString(p.code);
  row_loader_->run<std::vector<Row>>(
      [path, takes, codes](TaskContext&) {
        const Study study = Study::open(path);
        std::vector<Row> rows;
        for (const Take& take : takes) {
          Row row;
          row.take = take;
          row.persons = codes.count(take.participant_a) && codes.count(take.participant_b)
                            ? codes.at(take.participant_a) + QString::fromUtf8("–") +
                                  codes.at(take.participant_b)
                            : QString("?");
          for (Annotation& a : study.annotation_history(take.id)) {
            if (a.adjudicated) row.adjudicated = a;
            row.current[a.annotator] = std::move(a);
          }
          row.disagreement = peopleDisagree(row.current);
          rows.push_back(std::move(row));
        }
        return rows;
      },
      [this](std::vector<Row> rows) {
        rows_ = std::move(rows);
        fillTable();
        emit rowsLoaded();
      });
}

std::optional<Annotation> ClipsPage::shownAnnotation(const Row& row) const {
  const std::string me = sessionAnnotator().toStdString();
  if (auto it = row.current.find(me); !me.empty() && it != row.current.end()) return it->second;
  if (row.adjudicated) return row.adjudicated;
  for (const auto& [name, a] : row.current) {
    if (isPerson(name)) return a;
  }
  return std::nullopt;
}

QString ClipsPage::statusText(const Row& row) const {
  const auto a = shownAnnotation(row);
  if (!a || !a->accepted) return QStringLiteral("undecided");
  return *a->accepted ? QStringLiteral("accepted") : QStringLiteral("rejected");
}

void ClipsPage::fillTable() {
  const Id keep = shown_take_;
  {
    const QSignalBlocker block(table_);
    table_->setRowCount(0);
    table_->setRowCount(static_cast<int>(rows_.size()));
    for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
      const Row& row = rows_[r];
      const auto shown = shownAnnotation(row);
      auto suggested = row.current.find(kSuggestionAnnotator);
      const std::optional<int> suggested_contact =
          suggested != row.current.end() ? suggested->second.contact_frame : std::nullopt;
      const QStringList cells = {
          QString::fromStdString(row.take.key),
          row.persons,
          row.take.hands ? QString::fromStdString(row.take.hands->code()) : QString("-"),
          row.take.height ? QString::fromStdString(height_code(*row.take.height)) : QString("-"),
          frameText(suggested_contact),
          frameText(shown ? shown->contact_frame : std::nullopt),
          statusText(row),
          shown ? QString::fromStdString(annotate::flags_text(shown->flags)) : QString(),
          row.disagreement ? tr("yes") : QString()};
      for (int c = 0; c < Count; ++c) {
        auto* item = new QTableWidgetItem(cells[c]);
        item->setData(kTakeIdRole, QVariant::fromValue(row.take.id));
        table_->setItem(r, c, item);
      }
    }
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
    std::set<std::string> names;
    for (const Row& row : rows_) {
      for (const auto& [name, a] : row.current) names.insert(name);
    }
    for (const auto& name : names)
      annotator_->addItem(QString::fromStdString(name), QString::fromStdString(name));
    participant_->setCurrentIndex(std::max(0, participant_->findData(keep_participant)));
    annotator_->setCurrentIndex(std::max(0, annotator_->findData(keep_annotator)));
  }
  applyFilter();
  table_->resizeColumnsToContents();
  if (keep != 0) {
    selectTake(keep);
  } else if (visibleRows() > 0) {
    for (int r = 0; r < table_->rowCount(); ++r) {
      if (!table_->isRowHidden(r)) {
        table_->selectRow(r);
        break;
      }
    }
  }
}

void ClipsPage::applyFilter() {
  const QVariant participant = participant_->currentData();
  const QVariant hands = hands_->currentData();
  const QVariant height = height_->currentData();
  const QVariant status = status_->currentData();
  const QVariant flag = flag_->currentData();
  const QVariant annotator = annotator_->currentData();
  for (int r = 0; r < static_cast<int>(rows_.size()); ++r) {
    const Row& row = rows_[r];
    const auto shown = shownAnnotation(row);
    bool visible = true;
    if (participant.isValid()) {
      const Id p = participant.toLongLong();
      visible &= row.take.participant_a == p || row.take.participant_b == p;
    }
    if (hands.isValid())
      visible &= row.take.hands && QString::fromStdString(row.take.hands->code()) == hands;
    if (height.isValid())
      visible &= row.take.height && QString::fromStdString(height_code(*row.take.height)) == height;
    if (status.isValid()) visible &= statusText(row) == status.toString();
    if (flag.isValid()) visible &= shown && (shown->flags & flag.toUInt()) != 0;
    if (annotator.isValid()) visible &= row.current.count(annotator.toString().toStdString()) > 0;
    if (disagreement_->isChecked()) visible &= row.disagreement;
    table_->setRowHidden(r, !visible);
  }
  count_->setText(tr("%1 of %2 takes").arg(visibleRows()).arg(rows_.size()));
}

int ClipsPage::visibleRows() const {
  int n = 0;
  for (int r = 0; r < table_->rowCount(); ++r) n += table_->isRowHidden(r) ? 0 : 1;
  return n;
}

bool ClipsPage::selectTake(Id take_id) {
  for (int r = 0; r < table_->rowCount(); ++r) {
    if (table_->item(r, 0)->data(kTakeIdRole).toLongLong() != take_id) continue;
    if (table_->isRowHidden(r)) {
      for (QComboBox* b : {participant_, hands_, height_, status_, flag_, annotator_})
        b->setCurrentIndex(0);
      disagreement_->setChecked(false);
    }
    table_->selectRow(r);
    table_->setCurrentCell(r, 0);
    return true;
  }
  return false;
}

bool ClipsPage::loading() const {
  return loader_->running() || row_loader_->running();
}

const ClipsPage::Row* ClipsPage::rowOf(Id take_id) const {
  for (const Row& row : rows_) {
    if (row.take.id == take_id) return &row;
  }
  return nullptr;
}

void ClipsPage::onCurrentRowChanged() {
  const int r = table_->currentRow();
  if (r < 0 || !table_->item(r, 0)) return;
  wanted_take_ = table_->item(r, 0)->data(kTakeIdRole).toLongLong();
  if (!loader_->running() && wanted_take_ != shown_take_) startLoad();
}

void ClipsPage::startLoad() {
  if (!document_ || wanted_take_ == 0) return;
  const Id take_id = wanted_take_;
  attempted_take_ = take_id;
  const auto path = document_->path();
  const Row* row = rowOf(take_id);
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
        const Row* row = rowOf(loaded.take_id);
        if (!row) return;
        shown_take_ = loaded.take_id;
        frames_ = std::move(loaded.frames);
        suggested_contact_ = loaded.suggested_contact;
        view_->setSkeletonLayout(layout_by_name(row->take.layout));
        timeline_->setFrameCount(static_cast<int>(frames_.size()), row->take.fps);
        plot_->setDistances(std::move(loaded.distance_m));
        plot_->setSuggestedContact(suggested_contact_);
        if (!drafts_.count(shown_take_)) {
          // Start from the annotator's own version, else the suggestion's frame and hands.
          Annotation base;
          const std::string me = sessionAnnotator().toStdString();
          if (auto it = row->current.find(me); !me.empty() && it != row->current.end()) {
            base = it->second;
          } else if (auto s = row->current.find(kSuggestionAnnotator); s != row->current.end()) {
            base.contact_frame = s->second.contact_frame;
            base.hand_a = s->second.hand_a;
            base.hand_b = s->second.hand_b;
          }
          drafts_.emplace(shown_take_, annotate::AnnotationDraft(row->take, base, me));
        }
        info_->setText(tr("%1   %2   %3 frames")
                           .arg(QString::fromStdString(row->take.key), row->persons)
                           .arg(frames_.size()));
        showFrame(0);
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
  auto it = drafts_.find(shown_take_);
  return it == drafts_.end() ? nullptr : &it->second;
}

annotate::AnnotationDraft* ClipsPage::editableDraft() {
  auto it = drafts_.find(shown_take_);
  if (it == drafts_.end()) return nullptr;
  if (sessionAnnotator().isEmpty()) {
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Annotator"), tr("Your name:"),
                                               QLineEdit::Normal, QString(), &ok)
                             .trimmed();
    if (!ok || name.isEmpty()) return nullptr;
    setSessionAnnotator(name);
  }
  const std::string me = sessionAnnotator().toStdString();
  if (it->second.annotation().annotator != me) {
    // The name was given just now: the draft becomes this annotator's (edits carry over).
    it->second = annotate::AnnotationDraft(it->second.take(), it->second.annotation(), me);
  }
  return &it->second;
}

void ClipsPage::showDraft() {
  const auto* d = draft();
  const bool has = d != nullptr;
  for (QPushButton* b : hand_a_buttons_) b->setEnabled(has);
  for (QPushButton* b : hand_b_buttons_) b->setEnabled(has);
  for (QPushButton* b : flag_buttons_) b->setEnabled(has);
  for (QPushButton* b : {accept_, reject_}) b->setEnabled(has);
  undo_->setEnabled(has && d->can_undo());
  redo_->setEnabled(has && d->can_redo());
  save_->setEnabled(has && d->dirty());
  if (!has) {
    edit_state_->clear();
    plot_->setContact(std::nullopt);
    plot_->setTrim(std::nullopt, std::nullopt);
    return;
  }
  const Annotation& a = d->annotation();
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
  if (auto* d = editableDraft()) d->set_contact(frame);
  showDraft();
}

void ClipsPage::setContactHere() {
  setContact(timeline_->frame());
}

void ClipsPage::jumpToSuggestedContact() {
  if (suggested_contact_) timeline_->setFrame(*suggested_contact_);
}

void ClipsPage::setHandA(Hand hand) {
  if (auto* d = editableDraft()) d->set_hand_a(hand);
  showDraft();
}

void ClipsPage::setHandB(Hand hand) {
  if (auto* d = editableDraft()) d->set_hand_b(hand);
  showDraft();
}

void ClipsPage::toggleFlag(QualityFlag flag) {
  if (auto* d = editableDraft()) d->toggle_flag(flag);
  showDraft();
}

void ClipsPage::setTrimStartHere() {
  if (auto* d = editableDraft()) d->set_trim_start(timeline_->frame());
  showDraft();
}

void ClipsPage::setTrimEndHere() {
  if (auto* d = editableDraft()) d->set_trim_end(timeline_->frame());
  showDraft();
}

void ClipsPage::setAccepted(std::optional<bool> accepted) {
  if (auto* d = editableDraft()) d->set_accepted(accepted);
  showDraft();
}

void ClipsPage::undo() {
  if (auto it = drafts_.find(shown_take_); it != drafts_.end()) it->second.undo();
  showDraft();
}

void ClipsPage::redo() {
  if (auto it = drafts_.find(shown_take_); it != drafts_.end()) it->second.redo();
  showDraft();
}

bool ClipsPage::save() {
  auto* d = editableDraft();
  if (!d || !document_) return false;
  try {
    d->save(document_->study());
  } catch (const std::exception& e) {
    showError(this, tr("Annotation not saved"), QString::fromUtf8(e.what()));
    return false;
  }
  // The row shows the stored state: read back this take's versions (one small query).
  for (Row& row : rows_) {
    if (row.take.id != shown_take_) continue;
    row.current.clear();
    row.adjudicated.reset();
    for (Annotation& a : document_->study().annotation_history(row.take.id)) {
      if (a.adjudicated) row.adjudicated = a;
      row.current[a.annotator] = std::move(a);
    }
    row.disagreement = peopleDisagree(row.current);
  }
  const Id take = shown_take_;
  fillTable();
  showDraft();
  emit saved(take);
  return true;
}

void ClipsPage::keyPressEvent(QKeyEvent* event) {
  const auto mods = event->modifiers();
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
    default:
      break;
  }
  if (!timeline_->handleKey(event->key(), mods)) Page::keyPressEvent(event);
}

}  // namespace pairlab::studio
