// The Clips page: the page's widgets and what they are connected to.
#include <QCheckBox>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QTableView>

#include "app/studio/background_task.h"
#include "app/studio/clips_page.h"
#include "app/studio/distance_plot.h"
#include "app/studio/draft_keeper.h"
#include "app/studio/list_detail_layout.h"
#include "app/studio/skeleton_view.h"
#include "app/studio/study_writer.h"
#include "app/studio/timeline.h"

namespace pairlab::studio {

namespace {

const QString kAnnotatorSetting = QStringLiteral("clips/annotator");

QPushButton* button(const QString& text, const QString& tip, QWidget* parent) {
  auto* b = new QPushButton(text, parent);
  b->setToolTip(tip);
  b->setFocusPolicy(Qt::NoFocus);  // keys stay with the page
  return b;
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

}  // namespace pairlab::studio
