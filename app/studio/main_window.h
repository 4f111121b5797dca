// The studio's window: File menu (new, open, open a server study, recent, close), the page list on
// the left and the pages in a stack. It owns the open study (StudyDocument) and hands it to every
// page; the pages do the work. Opening and creating run on a BackgroundTask; errors become dialogs.
#pragma once

#include <QList>
#include <QMainWindow>
#include <QString>
#include <memory>
#include <vector>

#include "app/studio/server_connection.h"
#include "app/studio/study_watcher.h"
#include "dataset/types.h"

class QAction;
class QLabel;
class QListWidget;
class QMenu;
class QProgressBar;
class QStackedWidget;
class QToolButton;

namespace pairlab::studio {

class BackgroundTask;
class Page;
class StudyActions;
class StudyDocument;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Opens a study file on a worker; studyOpened or an error dialog follows. Like New and
  // Close, it first lets the pages ask to save unsaved work; a Cancel there stops it.
  void openStudy(const QString& path);
  // Creates a new study file (refused if it exists), then opens it.
  void newStudy(const QString& path);
  // False when the user cancelled (the study stays open).
  bool closeStudy();

  StudyDocument* document() const { return document_.get(); }
  // Plan, split, suggestions, import and export (the Study and File menus run these).
  StudyActions* actions() const { return actions_; }
  bool busy() const;
  // Help > Keyboard shortcuts (and `?`): the non-modal sheet, made on first use.
  void showShortcuts();

  // Page to page: a grid cell's takes on the Takes page; a take opened in Clips at its
  // contact frame.
  void showTakesOfCells(const QList<qint64>& plan_cells, const QString& label);
  void openInClips(Id take_id);

  // Pages by registry id ("participants", "grid", "takes"); nullptr when unknown.
  Page* page(const QString& id) const;
  template <typename T>
  T* page(const QString& id) const {
    return qobject_cast<T*>(page(id));
  }
  bool showPage(const QString& id);
  QString currentPageId() const;
  // Reads the named parts of the open study again (F5 reads all; StudyWatcher what others
  // changed).
  void reloadStudy(StudyWatcher::Parts parts);

 signals:
  void studyOpened(const QString& path);
  void studyClosed();
  void studyFailed(const QString& path, const QString& message);

 protected:
  // Quit and the window's close button ask like Close study; Cancel keeps the window.
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  // Every page's maybeSave(); false as soon as one is cancelled.
  bool pagesMaySave();
  void buildMenus();
  void updateRecentMenu();
  void adopt(std::unique_ptr<StudyDocument> document);
  // The status bar's word on the server of the open study (hidden for a file).
  void showConnection(ServerConnection::State state, const QString& reason);
  void startOpening(const QString& path, bool create);
  void startOpeningLocation(const QString& location, bool create);
  // Shows a task's progress and Cancel in the status bar while it runs.
  void watch(BackgroundTask* task);

  QListWidget* page_list_;
  QStackedWidget* stack_;
  std::vector<std::pair<QString, Page*>> pages_;
  std::unique_ptr<StudyDocument> document_;
  BackgroundTask* opener_;
  StudyActions* actions_;
  QWidget* shortcut_sheet_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  QLabel* status_;
  QProgressBar* progress_;
  QToolButton* cancel_;
  QLabel* connection_label_;
  ServerConnection* connection_;
  StudyWatcher* watcher_;
  QList<QAction*> needs_study_;  // the menu entries that act on the open study
  bool shown_once_ = false;
};

}  // namespace pairlab::studio
