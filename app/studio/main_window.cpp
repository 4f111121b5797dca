#include "app/studio/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QProgressBar>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTableView>
#include <QTimer>
#include <QToolButton>

#include "app/studio/background_task.h"
#include "app/studio/clips_page.h"
#include "app/studio/grid_page.h"
#include "app/studio/page.h"
#include "app/studio/pages.h"
#include "app/studio/participants_page.h"
#include "app/studio/recent_files.h"
#include "app/studio/server_connection.h"
#include "app/studio/server_study_dialog.h"
#include "app/studio/shortcuts.h"
#include "app/studio/study_actions.h"
#include "app/studio/study_document.h"
#include "app/studio/study_settings.h"
#include "app/studio/study_watcher.h"
#include "app/studio/takes_page.h"
#include "app/studio/train_page.h"
#include "app/studio/window_placement.h"
#include "dataset/study_location.h"

namespace pairlab::studio {
namespace {
const QString kStudyFilter = QObject::tr("PairLab studies (*.pairlab);;All files (*)");

struct Opened {
  Study study;
  StudySnapshot snapshot;
};
}  // namespace

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("PairLab Studio"));
  page_list_ = new QListWidget(this);
  page_list_->setFixedWidth(112);  // the pages get the room
  page_list_->setObjectName(QStringLiteral("pageList"));
  stack_ = new QStackedWidget(this);
  for (const PageEntry& entry : registeredPages()) {
    Page* page = entry.make();
    page->setObjectName(entry.id + QStringLiteral("Page"));
    stack_->addWidget(page);
    pages_.emplace_back(entry.id, page);
    page_list_->addItem(entry.title);
  }
  connect(page_list_, &QListWidget::currentRowChanged, stack_, &QStackedWidget::setCurrentIndex);
  page_list_->setCurrentRow(0);

  auto* central = new QWidget(this);
  auto* layout = new QHBoxLayout(central);
  layout->addWidget(page_list_);
  layout->addWidget(stack_, 1);
  setCentralWidget(central);

  status_ = new QLabel(tr("No study open."), this);
  status_->setObjectName(QStringLiteral("statusText"));
  status_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // long paths elide
  progress_ = new QProgressBar(this);
  progress_->setRange(0, 1000);
  progress_->setMaximumWidth(200);
  progress_->setTextVisible(false);  // "50%" was cut by the bar's edge; the message says how far
  progress_->hide();
  cancel_ = new QToolButton(this);
  cancel_->setText(tr("Cancel"));
  cancel_->hide();
  statusBar()->addWidget(status_, 1);
  statusBar()->addPermanentWidget(progress_);
  statusBar()->addPermanentWidget(cancel_);
  connection_label_ = new QLabel(this);
  connection_label_->setObjectName(QStringLiteral("connectionState"));
  connection_label_->hide();
  statusBar()->addPermanentWidget(connection_label_);
  connection_ = new ServerConnection(this);
  connect(connection_, &ServerConnection::stateChanged, this, &MainWindow::showConnection);
  watcher_ = new StudyWatcher(this);
  connect(watcher_, &StudyWatcher::changed, this,
          [this](StudyWatcher::Parts parts) { reloadStudy(parts); });

  opener_ = new BackgroundTask(this);
  actions_ = new StudyActions(this, this);
  watch(opener_);
  watch(actions_->task());
  connect(opener_, &BackgroundTask::cancelled, this, [this] {
    status_->setText(document_ ? document_->displayName() : tr("No study open."));
  });
  connect(actions_, &StudyActions::done, status_, &QLabel::setText);
  connect(actions_, &StudyActions::cancelled, this,
          [this](const QString& what) { status_->setText(tr("%1 cancelled.").arg(what)); });
  connect(cancel_, &QToolButton::clicked, opener_, &BackgroundTask::cancel);
  connect(cancel_, &QToolButton::clicked, actions_, &StudyActions::cancel);

  if (auto* grid = page<GridPage>(QStringLiteral("grid"))) {
    connect(grid, &GridPage::planRequested, actions_, &StudyActions::askPlan);
    connect(grid, &GridPage::cellActivated, this, &MainWindow::showTakesOfCells);
  }
  if (auto* people = page<ParticipantsPage>(QStringLiteral("participants")))
    connect(people, &ParticipantsPage::planRequested, actions_, &StudyActions::askPlan);
  if (auto* takes = page<TakesPage>(QStringLiteral("takes")))
    connect(takes, &TakesPage::openInClipsRequested, this, &MainWindow::openInClips);
  if (auto* train = page<TrainPage>(QStringLiteral("train")))
    connect(actions_, &StudyActions::splitsChanged, train, &TrainPage::reloadSplits);
  connect(page_list_, &QListWidget::currentRowChanged, this, [this] {
    if (document_) setStudySetting(document_->path(), QStringLiteral("page"), currentPageId());
  });

  buildMenus();
  for (QAction* action : needs_study_) action->setEnabled(false);
  placeWindow(this);
}

MainWindow::~MainWindow() {
  // Pages drop their pointers into the document before it goes.
  for (auto& [id, page] : pages_) page->setDocument(nullptr);
}

void MainWindow::watch(BackgroundTask* task) {
  connect(task, &BackgroundTask::started, this, [this] {
    progress_->setRange(0, 1000);
    progress_->setValue(0);
    progress_->show();
    cancel_->show();
  });
  connect(task, &BackgroundTask::progress, this, [this](double f, const QString& message) {
    // A negative fraction: the work cannot tell how far it is (a busy bar).
    if (f < 0) {
      progress_->setRange(0, 0);
    } else {
      progress_->setRange(0, 1000);
      progress_->setValue(static_cast<int>(f * 1000));
    }
    if (!message.isEmpty()) status_->setText(message);
  });
  connect(task, &BackgroundTask::finished, this, [this] {
    if (opener_->running() || actions_->busy()) return;
    progress_->hide();
    cancel_->hide();
  });
}

void MainWindow::showShortcuts() {
  if (!shortcut_sheet_) shortcut_sheet_ = makeShortcutSheet(this);
  shortcut_sheet_->show();
  shortcut_sheet_->raise();
}

void MainWindow::showTakesOfCells(const QList<qint64>& plan_cells, const QString& label) {
  auto* takes = page<TakesPage>(QStringLiteral("takes"));
  if (!takes) return;
  takes->showCells(std::vector<Id>(plan_cells.begin(), plan_cells.end()), label);
  showPage(QStringLiteral("takes"));
  takes->tableView()->setFocus();
}

void MainWindow::openInClips(Id take_id) {
  auto* clips = page<ClipsPage>(QStringLiteral("clips"));
  if (!clips) return;
  showPage(QStringLiteral("clips"));
  clips->openTake(take_id);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New study…"), QKeySequence::New, this,
                  [this] {
                    const QString path =
                        QFileDialog::getSaveFileName(this, tr("New study"), {}, kStudyFilter);
                    if (!path.isEmpty())
                      newStudy(path.endsWith(".pairlab") ? path : path + ".pairlab");
                  })
      ->setObjectName(QStringLiteral("newStudyAction"));
  file->addAction(tr("&Open study…"), QKeySequence::Open, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Open study"), {}, kStudyFilter);
    if (!path.isEmpty()) openStudy(path);
  });
  file->addAction(tr("Open &server study…"), this,
                  [this] {
                    ServerStudyDialog dialog(this);
                    if (dialog.exec() == QDialog::Accepted) openStudy(dialog.location());
                  })
      ->setObjectName(QStringLiteral("openServerStudyAction"));
  recent_menu_ = file->addMenu(tr("Open &recent"));
  connect(recent_menu_, &QMenu::aboutToShow, this, &MainWindow::updateRecentMenu);
  updateRecentMenu();
  file->addSeparator();
  needs_study_ << file->addAction(tr("&Import…"), this, [this] { actions_->askImport(); });
  needs_study_.back()->setObjectName(QStringLiteral("importAction"));
  needs_study_ << file->addAction(tr("&Export…"), this, [this] { actions_->askExport(); });
  needs_study_.back()->setObjectName(QStringLiteral("exportAction"));
  file->addSeparator();
  needs_study_ << file->addAction(tr("&Close study"), QKeySequence::Close, this,
                                  [this] { closeStudy(); });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* study = menuBar()->addMenu(tr("&Study"));
  needs_study_ << study->addAction(tr("Make &plan…"), this, [this] { actions_->askPlan(); });
  needs_study_.back()->setObjectName(QStringLiteral("planAction"));
  needs_study_ << study->addAction(tr("Make &split…"), this, [this] { actions_->askSplit(); });
  needs_study_.back()->setObjectName(QStringLiteral("splitAction"));
  needs_study_ << study->addAction(tr("S&uggest contacts for all takes"), this,
                                   [this] { actions_->suggestAll(); });
  needs_study_.back()->setObjectName(QStringLiteral("suggestAction"));
  needs_study_ << study->addAction(tr("&Clean every take…"), this,
                                   [this] { actions_->askCleanEveryTake(); });
  needs_study_.back()->setObjectName(QStringLiteral("cleanEveryTakeAction"));
  study->addSeparator();
  // What other programs wrote appears by itself (StudyWatcher); F5 reads it all now.
  needs_study_ << study->addAction(tr("&Reload"), QKeySequence(Qt::Key_F5), this, [this] {
    reloadStudy(StudyWatcher::Participants | StudyWatcher::Plan | StudyWatcher::Takes |
                StudyWatcher::Annotations | StudyWatcher::Training);
    if (document_) status_->setText(tr("Reloaded %1.").arg(document_->displayName()));
  });
  needs_study_.back()->setObjectName(QStringLiteral("reloadAction"));
  addAction(needs_study_.back());

  // Ctrl+1 ... Ctrl+7: the pages in the list's order, from anywhere in the window.
  QMenu* go = menuBar()->addMenu(tr("&Go"));
  for (std::size_t i = 0; i < pages_.size() && i < 9; ++i) {
    const QString id = pages_[i].first;
    QAction* to_page = go->addAction(page_list_->item(static_cast<int>(i))->text(), this,
                                     [this, id] { showPage(id); });
    to_page->setShortcut(QKeySequence(Qt::CTRL | static_cast<Qt::Key>(Qt::Key_1 + i)));
    to_page->setShortcutContext(Qt::WindowShortcut);
    to_page->setObjectName(id + QStringLiteral("PageAction"));
    addAction(to_page);
  }

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* keys = help->addAction(tr("&Keyboard shortcuts"), this, &MainWindow::showShortcuts);
  keys->setObjectName(QStringLiteral("shortcutsAction"));
  // `?` too; a line edit that has the focus keeps its own '?' (it overrides shortcuts for text).
  keys->setShortcuts({QKeySequence(Qt::Key_Question), QKeySequence::HelpContents});
  keys->setShortcutContext(Qt::WindowShortcut);
  addAction(keys);
}

void MainWindow::updateRecentMenu() {
  recent_menu_->clear();
  const QStringList files = RecentFiles::list();
  for (const QString& path : files) {
    recent_menu_->addAction(QFileInfo(path).fileName() + QStringLiteral("  (") + path + ")", this,
                            [this, path] { openStudy(path); });
  }
  if (files.isEmpty()) {
    recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  } else {
    recent_menu_->addSeparator();
    recent_menu_->addAction(tr("Clear list"), this, [] { RecentFiles::clear(); });
  }
}

void MainWindow::openStudy(const QString& path) {
  startOpening(path, false);
}

void MainWindow::newStudy(const QString& path) {
  startOpening(path, true);
}

bool MainWindow::busy() const {
  return opener_->running() || actions_->busy();
}

void MainWindow::startOpening(const QString& path, bool create) {
  if (opener_->running()) {
    showError(this, tr("Study not opened"), tr("Another study is still being opened."));
    return;
  }
  if (!pagesMaySave()) return;
  // A file's path is made absolute now: the Session page's OpenNI2 changes the working
  // directory, and Open recent then held a path that never existed.
  const QString location = StudyLocation::is_server_text(path.toStdString())
                               ? path
                               : QDir::cleanPath(QDir::current().absoluteFilePath(path));
  startOpeningLocation(location, create);
}

void MainWindow::startOpeningLocation(const QString& path, bool create) {
  // Shown before the location is read: it may yet be refused for the password it carries.
  status_->setText((create ? tr("Creating %1…") : tr("Opening %1…"))
                       .arg(QString::fromStdString(printable_location(path.toStdString()))));
  const std::filesystem::path file = path.toStdString();
  opener_->run<std::shared_ptr<Opened>>(
      [file, create](TaskContext& ctx) {
        ctx.report(0.1, create ? "Creating the study file…" : "Checking the study file…");
        StudyInfo info;
        info.name = file.stem().string();
        Study study = create ? Study::create(file, info) : Study::open(file);
        ctx.report(0.5, "Reading participants, plan and takes…");
        StudySnapshot snapshot = read_snapshot(study);
        ctx.report(1.0);
        return std::make_shared<Opened>(Opened{std::move(study), std::move(snapshot)});
      },
      [this, path](std::shared_ptr<Opened> opened) {
        adopt(
            std::make_unique<StudyDocument>(std::move(opened->study), std::move(opened->snapshot)));
        RecentFiles::add(path);
        emit studyOpened(path);
      });
  // One-shot: the failure of this open, with the path it was about.
  auto* context = new QObject(this);
  connect(opener_, &BackgroundTask::failed, context, [this, path](const QString& message) {
    status_->setText(document_ ? document_->displayName() : tr("No study open."));
    showError(this, tr("Study not opened"),
              tr("%1\n\n%2")
                  .arg(QString::fromStdString(printable_location(path.toStdString())), message));
    emit studyFailed(path, message);
  });
  connect(opener_, &BackgroundTask::finished, context, &QObject::deleteLater);
}

void MainWindow::adopt(std::unique_ptr<StudyDocument> document) {
  actions_->setDocument(nullptr);
  for (auto& [id, page] : pages_) page->setDocument(nullptr);
  document_ = std::move(document);
  for (auto& [id, page] : pages_) page->setDocument(document_.get());
  actions_->setDocument(document_.get());
  // The page this study was last worked on (per study: another study's never carries over).
  if (document_) {
    const QString last = studySetting(document_->path(), QStringLiteral("page")).toString();
    if (!last.isEmpty()) showPage(last);
  }
  const QString name = document_ ? document_->displayName() : QString();
  setWindowTitle(document_ ? tr("%1 — PairLab Studio").arg(name) : tr("PairLab Studio"));
  status_->setText(document_
                       ? QString::fromStdString(printable_location(document_->path().string()))
                       : tr("No study open."));
  connection_->follow(document_ ? QString::fromStdString(document_->path().string()) : QString());
  watcher_->follow(document_ ? QString::fromStdString(document_->path().string()) : QString());
  for (QAction* action : needs_study_) action->setEnabled(document_ != nullptr);
}

void MainWindow::reloadStudy(StudyWatcher::Parts parts) {
  if (!document_) return;
  // The takes' reload reads the plan cells and the reviews too.
  if (parts & StudyWatcher::Participants) document_->reloadParticipants();
  if (parts & StudyWatcher::Takes) {
    document_->refreshTakes();
  } else {
    if (parts & (StudyWatcher::Participants | StudyWatcher::Plan)) document_->reloadPlan();
    if (parts & StudyWatcher::Annotations) document_->reloadReviews();
  }
  if (parts & StudyWatcher::Training) {
    if (auto* train = page<TrainPage>(QStringLiteral("train"))) train->reloadStudy();
  }
}

void MainWindow::showConnection(ServerConnection::State state, const QString& reason) {
  using State = ServerConnection::State;
  connection_label_->setVisible(state == State::Connected || state == State::Lost);
  if (state == State::Connected) {
    const bool was_lost = connection_label_->text() == tr("Server unreachable");
    connection_label_->setText(tr("Server connected"));
    connection_label_->setToolTip(tr("The study is on a PostgreSQL server."));
    connection_label_->setStyleSheet({});
    if (was_lost) status_->setText(tr("The server is back; saving works again."));
  } else if (state == State::Lost) {
    connection_label_->setText(tr("Server unreachable"));
    connection_label_->setToolTip(reason);
    connection_label_->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold"));
    // Written on the status line too: what is shown as saved is on the server, what is
    // done now would not be.
    status_->setText(tr("The server went away (%1). What was saved is on the server; saving "
                        "fails until it is back.")
                         .arg(reason.section(QLatin1Char('\n'), 0, 0)));
  }
}

bool MainWindow::closeStudy() {
  if (!document_) return true;
  if (!pagesMaySave()) return false;
  adopt(nullptr);
  emit studyClosed();
  return true;
}

bool MainWindow::pagesMaySave() {
  if (!document_) return true;
  for (auto& [id, page] : pages_) {
    if (!page->maybeSave()) return false;
  }
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!pagesMaySave()) {
    event->ignore();
    return;
  }
  rememberWindow(this);
  QMainWindow::closeEvent(event);
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (shown_once_) return;
  shown_once_ = true;
  // The window manager frames the window after it is shown, in its own time: fit the framed
  // window to the screen when the frame is known (a few tries; each is a no-op once it fits).
  for (const int ms : {0, 150, 600, 1500})
    QTimer::singleShot(ms, this, [this] { fitAfterShow(this); });
}

Page* MainWindow::page(const QString& id) const {
  for (const auto& [page_id, page] : pages_) {
    if (page_id == id) return page;
  }
  return nullptr;
}

bool MainWindow::showPage(const QString& id) {
  for (std::size_t i = 0; i < pages_.size(); ++i) {
    if (pages_[i].first == id) {
      page_list_->setCurrentRow(static_cast<int>(i));
      return true;
    }
  }
  return false;
}

QString MainWindow::currentPageId() const {
  const int row = stack_->currentIndex();
  return row >= 0 && row < static_cast<int>(pages_.size()) ? pages_[row].first : QString();
}

}  // namespace pairlab::studio
