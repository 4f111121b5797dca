#include "app/studio/takes_page.h"

#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QTableView>
#include <QVBoxLayout>
#include <map>

#include "app/studio/background_task.h"
#include "app/studio/list_detail_layout.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_document.h"
#include "app/studio/take_model.h"
#include "app/studio/timeline.h"

namespace pairlab::studio {
namespace {

struct LoadedTake {
  Id take_id = 0;
  std::vector<Frame> frames;
  std::vector<Annotation> annotations;  // latest version per annotator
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
  columns.list->addWidget(table_, 1);
  columns.list->addWidget(count_);
  columns.detail->addWidget(info_);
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

void TakesPage::setDocument(StudyDocument* document) {
  if (document_) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_) {
    connect(document_, &StudyDocument::takesChanged, this, &TakesPage::refresh);
    connect(document_, &StudyDocument::participantsChanged, this, &TakesPage::refresh);
    view_->setFloorY(-document_->snapshot().info.sensor_height_m);
  }
  wanted_take_ = 0;
  attempted_take_ = 0;
  shown_take_ = 0;
  frames_.clear();
  view_->clear();
  timeline_->setFrameCount(0, 30.0);
  timeline_->setMarkers({});
  info_->setText(document_ ? tr("Select a take.") : tr("No study open."));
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
  requestTake(current.data(TakeModel::TakeIdRole).toLongLong());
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
  if (!timeline_->handleKey(event->key(), event->modifiers())) Page::keyPressEvent(event);
}

}  // namespace pairlab::studio
