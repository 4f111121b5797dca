#include "app/studio/takes_page.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QResizeEvent>
#include <QScrollBar>
#include <QShowEvent>
#include <QSplitter>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>
#include <map>
#include <set>

#include "app/studio/background_task.h"
#include "app/studio/list_detail_layout.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_document.h"
#include "app/studio/study_writer.h"
#include "app/studio/take_model.h"
#include "app/studio/timeline.h"
#include "capture/retrack.h"

namespace pairlab::studio {
namespace {

struct LoadedTake {
  Id take_id = 0;
  std::vector<Frame> frames;
  std::vector<Annotation> annotations;  // latest version per annotator
  std::vector<FrameVersion> versions;
};

QComboBox* filterBox(QWidget* parent) {
  auto* box = new QComboBox(parent);
  box->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  return box;
}

// The value a filter combo stands at; empty for its first entry, "any" (which carries no data).
template <typename T>
std::optional<T> chosen(const QComboBox* box) {
  const QVariant v = box->currentData();
  if (!v.isValid()) return std::nullopt;
  return static_cast<T>(v.toLongLong());
}

QColor markerColor(const std::string& annotator) {
  return annotator == kSimulatorAnnotator ? QColor(120, 120, 120) : QColor(214, 39, 40);
}

}  // namespace

TakesPage::TakesPage(QWidget* parent) : Page(parent) {
  takes_ = new TakeModel(this);
  filter_ = new TakeFilterModel(this);
  filter_->setSourceModel(takes_);
  table_ = new QTableView(this);
  table_->setModel(filter_);
  table_->setSortingEnabled(true);
  table_->sortByColumn(TakeModel::Key, Qt::AscendingOrder);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(22);
  table_->horizontalHeader()->setStretchLastSection(true);

  participant_ = filterBox(this);
  hands_ = filterBox(this);
  height_ = filterBox(this);
  status_ = filterBox(this);
  source_ = filterBox(this);
  count_ = new QLabel(this);
  cell_label_ = new QLabel(this);
  cell_label_->setObjectName(QStringLiteral("cellLabel"));
  clear_cells_ = new QToolButton(this);
  clear_cells_->setText(tr("All takes"));
  clear_cells_->setFocusPolicy(Qt::NoFocus);
  connect(clear_cells_, &QToolButton::clicked, this, &TakesPage::clearCells);
  open_in_clips_ = new QPushButton(tr("Open in Clips"), this);
  open_in_clips_->setObjectName(QStringLiteral("openInClips"));
  open_in_clips_->setToolTip(tr("Annotate this take, at its contact frame (Enter, double-click)"));
  open_in_clips_->setFocusPolicy(Qt::NoFocus);
  connect(open_in_clips_, &QPushButton::clicked, this, &TakesPage::openSelectedInClips);
  info_ = new QLabel(this);
  info_->setTextFormat(Qt::RichText);
  info_->setWordWrap(true);  // long keys must not widen the window
  view_ = new SkeletonView(this);
  timeline_ = new Timeline(this);
  loader_ = new BackgroundTask(this);
  // Rows of two keep the list narrow enough to leave the viewer most of the window.
  auto* filters = new QGridLayout;
  int cell = 0;
  for (auto [label, box] : {std::pair{tr("Participant"), participant_},
                            std::pair{tr("Hands"), hands_}, std::pair{tr("Height"), height_},
                            std::pair{tr("Status"), status_}, std::pair{tr("Source"), source_}}) {
    filters->addWidget(new QLabel(label, this), cell / 2, 2 * (cell % 2), Qt::AlignRight);
    filters->addWidget(box, cell / 2, 2 * (cell % 2) + 1);
    ++cell;
  }
  filters->setColumnStretch(4, 1);
  const ListDetailLayout columns = makeListDetailLayout(this);
  columns.list->addLayout(filters);
  auto* cell_row = new QHBoxLayout;
  cell_row->addWidget(cell_label_, 1);
  cell_row->addWidget(clear_cells_);
  columns.list->addLayout(cell_row);
  columns.list->addWidget(table_, 1);
  auto* under = new QHBoxLayout;
  under->addWidget(count_, 1);
  under->addWidget(open_in_clips_);
  columns.list->addLayout(under);
  clearCells();
  table_->installEventFilter(this);
  connect(table_, &QTableView::doubleClicked, this, &TakesPage::openSelectedInClips);
  columns.detail->addWidget(info_);
  columns.detail->addLayout(buildVersionsRow());
  columns.detail->addWidget(view_, 1);
  columns.detail->addWidget(timeline_);

  fillFilterControls();
  for (QComboBox* box : {participant_, hands_, height_, status_, source_})
    connect(box, &QComboBox::currentIndexChanged, this, &TakesPage::applyFilter);
  connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          &TakesPage::onCurrentRowChanged);
  connect(timeline_, &Timeline::frameChanged, this, &TakesPage::showFrame);
  connect(loader_, &BackgroundTask::failed, this,
          [this](const QString& message) { showError(this, tr("Take not loaded"), message); });
  // A selection made during a load is loaded next; a failed take is not retried on its own.
  connect(loader_, &BackgroundTask::finished, this, [this] {
    if (wanted_take_ != attempted_take_) startLoad();
  });
  setDocument(nullptr);
}

TakesPage::~TakesPage() = default;

void TakesPage::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  // Another study (or none): the retrack under way is the old study's. It stops (nothing is
  // written unless it was writing already) and says nothing about this one.
  if (retracker_->running()) retracker_->cancel();
  document_ = document;
  clearRetrackResult();
  writer_.reset(document_ ? new StudyWriter(document_->path()) : nullptr);
  if (document_) {
    connect(document_, &StudyDocument::takesChanged, this, &TakesPage::refresh);
    connect(document_, &StudyDocument::participantsChanged, this, &TakesPage::refresh);
    connect(document_, &StudyDocument::reviewsChanged, this, &TakesPage::refreshReviews);
    view_->setFloorY(-document_->snapshot().info.sensor_height_m);
  }
  wanted_take_ = 0;
  attempted_take_ = 0;
  shown_take_ = 0;
  frames_.clear();
  showVersions({}, Take{});
  view_->clear();
  timeline_->setFrameCount(0, 30.0);
  timeline_->setMarkers({});
  info_->setText(document_ ? tr("Select a take.") : tr("No study open."));
  clearCells();
  refresh();
  if (document_ && filter_->rowCount() > 0) table_->selectRow(0);
}

void TakesPage::fillFilterControls() {
  const QString any = tr("any");
  for (QComboBox* box : {participant_, hands_, height_, status_, source_}) {
    const QSignalBlocker block(box);
    box->clear();
    box->addItem(any);
  }
  // Participants are filled by refresh(), as they change with the study.
  // Hands are kept as their index in HandCombination::all().
  const auto all_hands = HandCombination::all();
  for (std::size_t i = 0; i < all_hands.size(); ++i)
    hands_->addItem(QString::fromStdString(all_hands[i].code()), static_cast<int>(i));
  for (Height h : {Height::High, Height::Middle, Height::Low})
    height_->addItem(QString::fromStdString(height_code(h)), static_cast<int>(h));
  for (TakeStatus s : {TakeStatus::Complete, TakeStatus::Recording, TakeStatus::Interrupted})
    status_->addItem(QString::fromStdString(take_status_code(s)), static_cast<int>(s));
  for (TakeSource s : {TakeSource::Virtual, TakeSource::Live, TakeSource::Oni, TakeSource::Import})
    source_->addItem(QString::fromStdString(take_source_code(s)), static_cast<int>(s));
}

void TakesPage::refresh() {
  const Id keep_participant =
      participant_->currentData().isValid() ? participant_->currentData().toLongLong() : 0;
  std::map<Id, QString> codes;
  std::vector<Take> takes;
  if (document_) {
    for (const Participant& p : document_->snapshot().participants)
      codes[p.id] = QString::fromStdString(p.code);
    takes = document_->snapshot().takes;
  }
  takes_->setTakes(std::move(takes), std::move(codes));
  refreshReviews();
  {
    const QSignalBlocker block(participant_);
    while (participant_->count() > 1) participant_->removeItem(1);
    if (document_) {
      for (const Participant& p : document_->snapshot().participants)
        participant_->addItem(QString::fromStdString(p.code), QVariant::fromValue(p.id));
    }
    participant_->setCurrentIndex(
        std::max(0, participant_->findData(QVariant::fromValue(keep_participant))));
  }
  applyFilter();
  table_->resizeColumnsToContents();
  fitListToColumns();
  refreshShownVersions();
}

void TakesPage::fitListToColumns() {
  // Every column in view at 1280 px (Status, Source and Frames were past the list's edge): the
  // list takes the width its columns need, up to 60 % of the page; a wider list the user
  // dragged stays.
  auto* splitter = findChild<QSplitter*>();
  if (!splitter || !isVisible() || splitter->count() != 2) return;
  const QHeaderView* header = table_->horizontalHeader();
  const QAbstractItemView* view = table_;  // sizeHintForColumn is public here
  int need = 2 * table_->frameWidth() + table_->verticalScrollBar()->sizeHint().width();
  for (int c = 0; c < header->count(); ++c) {
    int width = std::max(view->sizeHintForColumn(c), header->sectionSizeHint(c));
    // The stretched last section (Frames, right-aligned) is never narrower than the default.
    if (c == header->count() - 1 && header->stretchLastSection())
      width = std::max(width, header->defaultSectionSize());
    need += width;
  }
  const int total = splitter->width() - splitter->handleWidth();
  const int list = std::min(need, total * 60 / 100);
  if (total <= 0 || splitter->sizes().value(0) >= list) return;
  splitter->setSizes({list, total - list});
}

void TakesPage::showEvent(QShowEvent* event) {
  Page::showEvent(event);
  fitListToColumns();
}

void TakesPage::resizeEvent(QResizeEvent* event) {
  Page::resizeEvent(event);
  fitListToColumns();
}

void TakesPage::applyFilter() {
  TakeFilter f;
  f.participant = chosen<Id>(participant_);
  if (auto h = chosen<int>(hands_)) f.hands = HandCombination::all().at(*h);
  f.height = chosen<Height>(height_);
  f.status = chosen<TakeStatus>(status_);
  f.source = chosen<TakeSource>(source_);
  filter_->setTakeFilter(f);
  count_->setText(tr("%1 of %2 takes").arg(filter_->rowCount()).arg(takes_->rowCount()));
}

void TakesPage::refreshReviews() {
  std::set<Id> unsaved;
  std::map<Id, annotate::TakeReview> reviews;
  if (document_) {
    reviews = document_->reviews();
    for (const Take& t : document_->snapshot().takes) {
      if (document_->unsaved(t.id)) unsaved.insert(t.id);
    }
  }
  takes_->setReviews(std::move(reviews), std::move(unsaved));
}

void TakesPage::showCells(const std::vector<Id>& plan_cells, const QString& label) {
  for (QComboBox* box : {participant_, hands_, height_, status_, source_}) {
    const QSignalBlocker block(box);
    box->setCurrentIndex(0);
  }
  filter_->setPlanCells(std::set<Id>(plan_cells.begin(), plan_cells.end()));
  cell_label_->setText(tr("Cell %1").arg(label));
  cell_label_->show();
  clear_cells_->show();
  applyFilter();
  if (filter_->rowCount() > 0) table_->selectRow(0);
}

void TakesPage::clearCells() {
  filter_->setPlanCells(std::nullopt);
  cell_label_->clear();
  cell_label_->hide();
  clear_cells_->hide();
  applyFilter();
}

QString TakesPage::cellLabel() const {
  return filter_->planCells() ? cell_label_->text() : QString();
}

void TakesPage::openSelectedInClips() {
  const QModelIndex current = table_->selectionModel()->currentIndex();
  if (!current.isValid()) return;
  emit openInClipsRequested(current.data(TakeModel::TakeIdRole).toLongLong());
}

bool TakesPage::handlePageKey(int key, Qt::KeyboardModifiers modifiers) {
  if (key == Qt::Key_Return || key == Qt::Key_Enter) {
    openSelectedInClips();
    return true;
  }
  return timeline_->handleKey(key, modifiers);
}

bool TakesPage::eventFilter(QObject* watched, QEvent* event) {
  if (watched == table_ && event->type() == QEvent::KeyPress) {
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() != Qt::Key_Up && key->key() != Qt::Key_Down &&
        handlePageKey(key->key(), key->modifiers()))
      return true;
  }
  return Page::eventFilter(watched, event);
}

bool TakesPage::selectTake(Id take_id) {
  auto find_row = [&] {
    for (int r = 0; r < filter_->rowCount(); ++r) {
      if (filter_->index(r, 0).data(TakeModel::TakeIdRole).toLongLong() == take_id) return r;
    }
    return -1;
  };
  int row = find_row();
  if (row < 0) {
    for (QComboBox* box : {participant_, hands_, height_, status_, source_})
      box->setCurrentIndex(0);
    if (filter_->planCells()) clearCells();
    row = find_row();
  }
  if (row < 0) return false;
  table_->selectRow(row);
  return true;
}

bool TakesPage::loading() const {
  return loader_->running();
}

void TakesPage::onCurrentRowChanged() {
  const QModelIndex current = table_->selectionModel()->currentIndex();
  if (!current.isValid()) return;
  const Id take_id = current.data(TakeModel::TakeIdRole).toLongLong();
  // The user moved on to another take: what a retrack said is kept until then (a reload that
  // selects the take shown again is no move).
  if (take_id != wanted_take_ && take_id != retrack_said_take_) clearRetrackResult();
  requestTake(take_id);
}

void TakesPage::requestTake(Id take_id) {
  wanted_take_ = take_id;
  if (!loader_->running() && wanted_take_ != shown_take_) startLoad();
}

void TakesPage::startLoad() {
  if (!document_ || wanted_take_ == 0) return;
  const Id take_id = wanted_take_;
  attempted_take_ = take_id;
  const auto path = document_->path();
  loader_->run<LoadedTake>(
      [path, take_id](TaskContext&) {
        // A connection of its own: Study objects are not shared between threads.
        const Study study = Study::open(path, StudyAccess::ReadOnly);
        LoadedTake loaded;
        loaded.take_id = take_id;
        loaded.frames = study.frames(take_id);
        loaded.versions = study.frame_versions(take_id);
        std::map<std::string, Annotation> latest;
        for (Annotation& a : study.annotation_history(take_id)) latest[a.annotator] = std::move(a);
        for (auto& [name, a] : latest) loaded.annotations.push_back(std::move(a));
        return loaded;
      },
      [this](LoadedTake loaded) {
        if (!document_ || loaded.take_id != wanted_take_) return;  // superseded: load the next
        const Take* take = nullptr;
        for (const Take& t : takes_->takes()) {
          if (t.id == loaded.take_id) take = &t;
        }
        if (!take) return;  // the study changed under the load
        showVersions(std::move(loaded.versions), *take);
        const Layout& layout = layout_by_name(take->layout);
        shown_take_ = loaded.take_id;
        frames_ = std::move(loaded.frames);
        std::vector<TimelineMarker> markers;
        for (const Annotation& a : loaded.annotations) {
          if (a.contact_frame)
            markers.push_back({*a.contact_frame, markerColor(a.annotator),
                               tr("contact (%1)").arg(QString::fromStdString(a.annotator))});
        }
        view_->setSkeletonLayout(layout);
        timeline_->setFrameCount(static_cast<int>(frames_.size()), take->fps);
        timeline_->setMarkers(std::move(markers));
        showFrame(0);
        view_->resetView();
        const QString a = document_->participantCode(take->participant_a);
        const QString b = document_->participantCode(take->participant_b);
        info_->setText(
            tr("<b>%1</b> &nbsp; <span style='color:%2'>A %3</span> &nbsp; "
               "<span style='color:%4'>B %5</span> &nbsp; %6 %7 &nbsp; %8 frames at "
               "%9 fps &nbsp; %10")
                .arg(QString::fromStdString(take->key).toHtmlEscaped())
                .arg(
                    SkeletonView::color(SkeletonView::Set::Primary, SkeletonView::Person::A).name())
                .arg(a.toHtmlEscaped())
                .arg(
                    SkeletonView::color(SkeletonView::Set::Primary, SkeletonView::Person::B).name())
                .arg(b.toHtmlEscaped())
                .arg(take->hands ? QString::fromStdString(take->hands->code()) : "–")
                .arg(take->height ? QString::fromStdString(height_code(*take->height)) : "–")
                .arg(frames_.size())
                .arg(take->fps)
                .arg(QString::fromStdString(layout.name)));
        emit takeShown(shown_take_);
      });
}

void TakesPage::showFrame(int frame) {
  if (frame < 0 || frame >= static_cast<int>(frames_.size())) return;
  view_->setPersons(frames_[frame].a, frames_[frame].b);
}

void TakesPage::keyPressEvent(QKeyEvent* event) {
  const QModelIndex current = table_->selectionModel()->currentIndex();
  if (event->key() == Qt::Key_Down || event->key() == Qt::Key_Up) {
    // From anywhere on the page, as from the list: the next or previous take.
    const int row =
        (current.isValid() ? current.row() : -1) + (event->key() == Qt::Key_Down ? 1 : -1);
    if (row >= 0 && row < filter_->rowCount()) table_->selectRow(row);
    return;
  }
  if (!handlePageKey(event->key(), event->modifiers())) Page::keyPressEvent(event);
}

}  // namespace pairlab::studio
