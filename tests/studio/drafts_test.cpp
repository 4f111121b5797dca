#include "tests/studio/drafts_test.h"

#include <QApplication>
#include <QDate>
#include <QInputDialog>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <QTextStream>
#include <QTimer>
#include <QtTest>
#include <iostream>

#include "annotate/records.h"
#include "app/studio/clips_page.h"
#include "app/studio/draft_keeper.h"
#include "app/studio/study_document.h"
#include "app/studio/timeline.h"
#include "dataset/study.h"
#include "tests/support/pairlab_process.h"

namespace pairlab::studio::testing {
namespace {

constexpr int kWaitMs = 20000;
// The suggestion stored in the fixture and what the annotator saves instead: far enough apart
// that a draft from one cannot pass for the other.
constexpr int kSuggested = 18;
constexpr int kAnnotated = 23;

// Answers the next modal box named `name` (the page runs it with exec()) with `button`, and
// remembers what it said. A box that never comes leaves answered() false.
class BoxAnswer : public QObject {
 public:
  BoxAnswer(QString name, QMessageBox::StandardButton button)
      : name_(std::move(name)), button_(button) {
    connect(&timer_, &QTimer::timeout, this, &BoxAnswer::look);
    timer_.start(10);
  }
  bool answered() const { return count_ > 0; }
  int count() const { return count_; }
  const QString& text() const { return text_; }

 private:
  void look() {
    for (QWidget* w : QApplication::topLevelWidgets()) {
      auto* box = qobject_cast<QMessageBox*>(w);
      if (!box || !box->isVisible() || box->objectName() != name_ || !box->button(button_))
        continue;
      text_ = box->text() + QStringLiteral("\n") + box->informativeText();
      ++count_;
      timer_.stop();
      box->button(button_)->click();
      return;
    }
  }
  QString name_;
  QMessageBox::StandardButton button_;
  QTimer timer_;
  QString text_;
  int count_ = 0;
};

// Types `text` into the next QInputDialog and presses OK.
class NameAnswer : public QObject {
 public:
  explicit NameAnswer(QString text) : text_(std::move(text)) {
    connect(&timer_, &QTimer::timeout, this, [this] {
      for (QWidget* w : QApplication::topLevelWidgets()) {
        auto* dialog = qobject_cast<QInputDialog*>(w);
        if (!dialog || !dialog->isVisible()) continue;
        dialog->setTextValue(text_);
        answered_ = true;
        timer_.stop();
        dialog->accept();
        return;
      }
    });
    timer_.start(10);
  }
  bool answered() const { return answered_; }

 private:
  QString text_;
  QTimer timer_;
  bool answered_ = false;
};

ClipsPage* showClips(MainWindow& window, Id take) {
  window.showPage(QStringLiteral("clips"));
  auto* page = window.page<ClipsPage>(QStringLiteral("clips"));
  if (!page) return nullptr;
  QSignalSpy rows(page, &ClipsPage::rowsLoaded);
  if (page->model()->rowCount() == 0 && !rows.wait(kWaitMs)) return nullptr;
  if (!page->selectTake(take)) return nullptr;
  if (!QTest::qWaitFor([&] { return page->shownTakeId() == take && !page->loading(); }, kWaitMs))
    return nullptr;
  page->setFocus();
  return page;
}

// The annotator's edits of the report, with the page's keys.
void annotateWithKeys(ClipsPage* page, int contact) {
  page->timeline()->setFrame(contact);
  QTest::keyClick(page, Qt::Key_C);
  QTest::keyClick(page, Qt::Key_1);  // A: left
  QTest::keyClick(page, Qt::Key_8);  // B: right
  QTest::keyClick(page, Qt::Key_G);  // glitch
  QTest::keyClick(page, Qt::Key_A);  // accept
}

// What `pairlab annotate set STUDY TAKE --annotator NAME --contact F` does, on a connection of
// its own: the annotator's previous version with the contact changed, appended. (Run through
// the real `pairlab` process, the studio's connection currently fails with "disk I/O error":
// issue 8 item 3, the lead's fix of how study files are opened.)
// The same annotator in a terminal: a real `pairlab annotate set` next to the open studio.
void annotateElsewhere(const std::filesystem::path& path, Id take, const std::string& annotator,
                       int contact) {
  const auto run = test_support::run_pairlab("annotate set " + path.string() + " " +
                                             std::to_string(take) + " --annotator " + annotator +
                                             " --contact " + std::to_string(contact));
  if (run.exit_code != 0) QFAIL(qPrintable(QString::fromStdString(run.output)));
}

bool isTheAnnotatedVersion(const Annotation& a, int contact) {
  return a.contact_frame == contact && a.hand_a == Hand::Left && a.hand_b == Hand::Right &&
         a.flags == static_cast<unsigned>(kFlagTrackingGlitch) && a.accepted == true;
}

std::vector<Annotation> versionsBy(const std::filesystem::path& path, Id take,
                                   const std::string& annotator) {
  std::vector<Annotation> out;
  for (Annotation& a : Study::open(path).annotation_history(take)) {
    if (a.annotator == annotator) out.push_back(std::move(a));
  }
  return out;
}

QString markOf(ClipsPage* page, Id take) {
  const ClipTableModel* model = page->model();
  for (int r = 0; r < model->rowCount(); ++r) {
    if (model->index(r, ClipsPage::Key).data(ClipTableModel::kTakeIdRole).toLongLong() == take)
      return model->index(r, ClipsPage::Unsaved).data().toString();
  }
  return QStringLiteral("(no row)");
}

void storeSuggestion(const std::filesystem::path& path, Id take) {
  Study study = Study::open(path);
  Annotation s;
  s.take_id = take;
  s.annotator = kSuggestionAnnotator;
  s.contact_frame = kSuggested;
  s.hand_a = Hand::Right;
  s.hand_b = Hand::Right;
  s.confidence = 0.7;
  annotate::save_annotation(study, s, true);
}

}  // namespace

void DraftsTest::init() {
  fixture_ = std::make_unique<FixtureStudy>();
  build_fixture(*fixture_);
  storeSuggestion(fixture_->path, fixture_->first_take);
  ClipsPage::setRememberedAnnotator(QStringLiteral("ana"));
  newWindow();
}

void DraftsTest::cleanup() {
  window_.reset();
  fixture_.reset();
}

void DraftsTest::newWindow() {
  window_.reset();  // the old one first: its drafts reach the file before the new one reads
  window_ = std::make_unique<MainWindow>();
  window_->resize(1300, 860);
  window_->show();
}

void DraftsTest::openFixture() {
  QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
  window_->openStudy(QString::fromStdString(fixture_->path.string()));
  QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
}

void DraftsTest::reopenedStudioStartsFromTheAnnotatorsSavedVersionNotTheSuggestion() {
  const Id take = fixture_->first_take;
  openFixture();
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  QCOMPARE(page->draft()->annotation().contact_frame, std::optional<int>(kSuggested));
  annotateWithKeys(page, kAnnotated);
  QTest::keyClick(page, Qt::Key_S, Qt::ControlModifier);
  QCOMPARE(versionsBy(fixture_->path, take, "ana").size(), 1u);

  // Quit (nothing is unsaved, so nothing is asked) and start again on the same file.
  BoxAnswer unexpected(QStringLiteral("unsavedDraftsBox"), QMessageBox::Cancel);
  QVERIFY(window_->close());
  QVERIFY(!unexpected.answered());
  newWindow();
  openFixture();
  page = showClips(*window_, take);
  QVERIFY(page);
  QCOMPARE(page->annotator(), QStringLiteral("ana"));
  const annotate::AnnotationDraft* d = page->draft();
  QVERIFY(d);
  QVERIFY2(isTheAnnotatedVersion(d->annotation(), kAnnotated),
           qPrintable(
               QStringLiteral("draft contact %1").arg(d->annotation().contact_frame.value_or(-1))));
  QCOMPARE(d->base_version(), 1);
  QVERIFY(!d->dirty());
  QCOMPARE(markOf(page, take), QString());

  // Ctrl+S without changes stores nothing new.
  QTest::keyClick(page, Qt::Key_S, Qt::ControlModifier);
  const auto versions = versionsBy(fixture_->path, take, "ana");
  QCOMPARE(versions.size(), 1u);
  QVERIFY(isTheAnnotatedVersion(versions.back(), kAnnotated));
}

void DraftsTest::nameEnteredAgainLoadsTheSavedVersionAndSaveWithoutChangesStoresNothing() {
  const Id take = fixture_->first_take;
  openFixture();
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  annotateWithKeys(page, kAnnotated);
  QTest::keyClick(page, Qt::Key_S, Qt::ControlModifier);

  // A studio that does not know the name yet (another machine, settings lost): the draft
  // shows the suggestion until the annotator says who they are.
  ClipsPage::setRememberedAnnotator(QString());
  newWindow();
  openFixture();
  page = showClips(*window_, take);
  QVERIFY(page);
  QVERIFY(page->annotator().isEmpty());
  QCOMPARE(page->draft()->annotation().contact_frame, std::optional<int>(kSuggested));
  {
    NameAnswer name(QStringLiteral("ana"));
    QTest::keyClick(page, Qt::Key_S, Qt::ControlModifier);
    QVERIFY(name.answered());
  }
  QCOMPARE(page->annotator(), QStringLiteral("ana"));
  QVERIFY(isTheAnnotatedVersion(page->draft()->annotation(), kAnnotated));
  QVERIFY(!page->draft()->dirty());
  auto versions = versionsBy(fixture_->path, take, "ana");
  QCOMPARE(versions.size(), 1u);
  QVERIFY(isTheAnnotatedVersion(versions.back(), kAnnotated));

  // The first edit after the name applies to the saved version, not to the suggestion.
  ClipsPage::setRememberedAnnotator(QString());
  newWindow();
  openFixture();
  page = showClips(*window_, take);
  QVERIFY(page);
  {
    NameAnswer name(QStringLiteral("ana"));
    QTest::keyClick(page, Qt::Key_G);  // glitch off
    QVERIFY(name.answered());
  }
  const Annotation& a = page->draft()->annotation();
  QCOMPARE(a.contact_frame, std::optional<int>(kAnnotated));
  QCOMPARE(a.flags, 0u);
  QCOMPARE(a.accepted, std::optional<bool>(true));
  QVERIFY(page->draft()->dirty());
}

void DraftsTest::annotatorNameIsRememberedAndSwitchingReloadsEveryDraft() {
  const Id take = fixture_->first_take;
  openFixture();
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  annotateWithKeys(page, kAnnotated);
  QTest::keyClick(page, Qt::Key_S, Qt::ControlModifier);

  // Switch with the page's button and its name dialog: nothing unsaved, nothing asked.
  {
    BoxAnswer unexpected(QStringLiteral("unsavedDraftsBox"), QMessageBox::Cancel);
    NameAnswer name(QStringLiteral("bob"));
    auto* button = page->findChild<QPushButton*>(QStringLiteral("switchAnnotator"));
    QVERIFY(button);
    button->click();
    QVERIFY(name.answered());
    QVERIFY(!unexpected.answered());
  }
  QCOMPARE(page->annotator(), QStringLiteral("bob"));
  QCOMPARE(QSettings().value(QStringLiteral("clips/annotator")).toString(), QStringLiteral("bob"));
  // Bob has no version: his draft starts from the suggestion.
  QCOMPARE(page->draft()->annotation().contact_frame, std::optional<int>(kSuggested));
  QCOMPARE(page->draft()->annotation().accepted, std::optional<bool>());
  page->timeline()->setFrame(kAnnotated + 2);
  QTest::keyClick(page, Qt::Key_C);
  QVERIFY(page->draft()->dirty());

  // Back to ana: bob's edit is asked about (saved here), ana's draft is her version again.
  {
    BoxAnswer save(QStringLiteral("unsavedDraftsBox"), QMessageBox::Save);
    QVERIFY(page->switchAnnotator(QStringLiteral("ana")));
    QVERIFY(save.answered());
    QVERIFY2(save.text().contains(QStringLiteral("bob")), qPrintable(save.text()));
  }
  const auto bob = versionsBy(fixture_->path, take, "bob");
  QCOMPARE(bob.size(), 1u);
  QCOMPARE(bob.back().contact_frame, std::optional<int>(kAnnotated + 2));
  QVERIFY(isTheAnnotatedVersion(page->draft()->annotation(), kAnnotated));
  QCOMPARE(page->draft()->annotation().annotator, std::string("ana"));

  // Cancel keeps the annotator and the draft.
  QTest::keyClick(page, Qt::Key_X);  // reject
  {
    BoxAnswer cancel(QStringLiteral("unsavedDraftsBox"), QMessageBox::Cancel);
    QVERIFY(!page->switchAnnotator(QStringLiteral("bob")));
    QVERIFY(cancel.answered());
  }
  QCOMPARE(page->annotator(), QStringLiteral("ana"));
  QCOMPARE(page->draft()->annotation().accepted, std::optional<bool>(false));

  // The remembered name comes back in a new studio.
  {
    BoxAnswer discard(QStringLiteral("unsavedDraftsBox"), QMessageBox::Discard);
    QVERIFY(window_->closeStudy());
    QVERIFY(discard.answered());
  }
  newWindow();
  openFixture();
  page = showClips(*window_, take);
  QVERIFY(page);
  QCOMPARE(page->annotator(), QStringLiteral("ana"));
  QVERIFY(isTheAnnotatedVersion(page->draft()->annotation(), kAnnotated));
}

void DraftsTest::takesWithUnsavedEditsAreMarkedInTheList() {
  const Id take = fixture_->first_take;
  openFixture();
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  const QString mark = QString::fromUtf8("\u25CF");
  QCOMPARE(markOf(page, take), QString());
  QTest::keyClick(page, Qt::Key_G);
  QCOMPARE(markOf(page, take), mark);
  // Another take shown: the first keeps its mark, the new one has none.
  page = showClips(*window_, fixture_->import_take);
  QVERIFY(page);
  QCOMPARE(markOf(page, take), mark);
  QCOMPARE(markOf(page, fixture_->import_take), QString());
  int marked = 0;
  for (int r = 0; r < page->model()->rowCount(); ++r)
    marked += page->model()->index(r, ClipsPage::Unsaved).data().toString() == mark ? 1 : 0;
  QCOMPARE(marked, 1);
  page = showClips(*window_, take);
  QTest::keyClick(page, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(markOf(page, take), QString());
  QTest::keyClick(page, Qt::Key_Y, Qt::ControlModifier);
  QCOMPARE(markOf(page, take), mark);
  QTest::keyClick(page, Qt::Key_S, Qt::ControlModifier);
  QCOMPARE(markOf(page, take), QString());
  QCOMPARE(page->unsavedDrafts(), 0);
}

void DraftsTest::closeOpenAndQuitAskToSaveDiscardOrCancel() {
  const Id take = fixture_->first_take;
  FixtureStudy other;
  build_fixture(other);
  openFixture();
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  annotateWithKeys(page, kAnnotated);
  StudyDocument* document = window_->document();

  // Cancel on each of the three keeps the study, the window and the draft.
  {
    BoxAnswer cancel(QStringLiteral("unsavedDraftsBox"), QMessageBox::Cancel);
    QVERIFY(!window_->closeStudy());
    QCOMPARE(cancel.count(), 1);
    const QString key = QString::fromStdString(Study::open(fixture_->path).take(take).key);
    QVERIFY2(cancel.text().contains(QStringLiteral("Edits by ana not saved yet in 1 take: ") + key),
             qPrintable(cancel.text()));
  }
  {
    BoxAnswer cancel(QStringLiteral("unsavedDraftsBox"), QMessageBox::Cancel);
    window_->openStudy(QString::fromStdString(other.path.string()));
    QCOMPARE(cancel.count(), 1);
    QVERIFY(!window_->busy());
  }
  {
    BoxAnswer cancel(QStringLiteral("unsavedDraftsBox"), QMessageBox::Cancel);
    QVERIFY(!window_->close());
    QCOMPARE(cancel.count(), 1);
  }
  QVERIFY(window_->isVisible());
  QCOMPARE(window_->document(), document);
  QVERIFY(page->draft()->dirty());
  QVERIFY(versionsBy(fixture_->path, take, "ana").empty());

  // Discard on Close: closed, nothing saved, nothing kept.
  {
    BoxAnswer discard(QStringLiteral("unsavedDraftsBox"), QMessageBox::Discard);
    QVERIFY(window_->closeStudy());
    QVERIFY(discard.answered());
  }
  QVERIFY(!window_->document());
  QVERIFY(versionsBy(fixture_->path, take, "ana").empty());
  QVERIFY(Study::open(fixture_->path).kept_drafts().empty());

  // Save on opening another study: saved, then the other one opens.
  openFixture();
  page = showClips(*window_, take);
  QVERIFY(page);
  annotateWithKeys(page, kAnnotated);
  {
    BoxAnswer save(QStringLiteral("unsavedDraftsBox"), QMessageBox::Save);
    QSignalSpy opened(window_.get(), &MainWindow::studyOpened);
    window_->openStudy(QString::fromStdString(other.path.string()));
    QVERIFY(save.answered());
    QTRY_COMPARE_WITH_TIMEOUT(opened.count(), 1, kWaitMs);
  }
  QCOMPARE(window_->document()->path(), other.path);
  auto versions = versionsBy(fixture_->path, take, "ana");
  QCOMPARE(versions.size(), 1u);
  QVERIFY(isTheAnnotatedVersion(versions.back(), kAnnotated));

  // Save on Quit.
  page = showClips(*window_, other.first_take);
  QVERIFY(page);
  annotateWithKeys(page, kAnnotated + 1);
  {
    BoxAnswer save(QStringLiteral("unsavedDraftsBox"), QMessageBox::Save);
    QVERIFY(window_->close());
    QVERIFY(save.answered());
  }
  QVERIFY(!window_->isVisible());
  versions = versionsBy(other.path, other.first_take, "ana");
  QCOMPARE(versions.size(), 1u);
  QVERIFY(isTheAnnotatedVersion(versions.back(), kAnnotated + 1));
  QVERIFY(Study::open(other.path).kept_drafts().empty());
  window_.reset();
}

void DraftsTest::draftsOfAKilledStudioProcessAreOfferedBackAndRestored() {
  const Id take = fixture_->first_take;
  const QString path = QString::fromStdString(fixture_->path.string());
  {
    // A real studio process, SIGKILLed once it has said the draft is in the file.
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    child.start(QCoreApplication::applicationFilePath(),
                {QStringLiteral("--crash-child"), path, QString::number(take)});
    QVERIFY(child.waitForStarted(kWaitMs));
    QByteArray said;
    while (!said.contains("kept\n") && child.state() == QProcess::Running) {
      if (child.waitForReadyRead(kWaitMs))
        said += child.readAllStandardOutput();
      else
        break;
    }
    QVERIFY2(said.contains("kept\n"), said.constData());
    child.kill();
    QVERIFY(child.waitForFinished(kWaitMs));
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);
  }
  // The draft is kept, and it is not a saved version.
  QVERIFY(versionsBy(fixture_->path, take, "ana").empty());
  QCOMPARE(Study::open(fixture_->path).kept_drafts().size(), 1u);

  BoxAnswer restore(QStringLiteral("restoreDraftsBox"), QMessageBox::Yes);
  openFixture();
  window_->showPage(QStringLiteral("clips"));
  QTRY_VERIFY_WITH_TIMEOUT(restore.answered(), kWaitMs);
  QVERIFY2(restore.text().contains(QStringLiteral("Restore 1 unsaved draft of ana from ")),
           qPrintable(restore.text()));
  QVERIFY2(restore.text().contains(QDate::currentDate().toString(QStringLiteral("yyyy-MM-dd"))),
           qPrintable(restore.text()));
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  QVERIFY(page->draft()->dirty());
  QVERIFY(isTheAnnotatedVersion(page->draft()->annotation(), kAnnotated));
  QCOMPARE(markOf(page, take), QString::fromUtf8("\u25CF"));
  // Undo goes back to where the draft started (the suggestion); redo to the restored edits.
  QTest::keyClick(page, Qt::Key_Z, Qt::ControlModifier);
  QCOMPARE(page->draft()->annotation().contact_frame, std::optional<int>(kSuggested));
  QTest::keyClick(page, Qt::Key_Y, Qt::ControlModifier);
  QTest::keyClick(page, Qt::Key_S, Qt::ControlModifier);
  const auto versions = versionsBy(fixture_->path, take, "ana");
  QCOMPARE(versions.size(), 1u);
  QVERIFY(isTheAnnotatedVersion(versions.back(), kAnnotated));
  QVERIFY(Study::open(fixture_->path).kept_drafts().empty());
}

void DraftsTest::draftsOfAWindowClosedWithoutAskingCanBeDiscardedOnTheNextStart() {
  const Id take = fixture_->first_take;
  openFixture();
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  annotateWithKeys(page, kAnnotated);
  QTest::keyClick(page, Qt::Key_S, Qt::ControlModifier);
  QTest::keyClick(page, Qt::Key_X);  // reject, not saved
  newWindow();                       // destroyed, not closed: nothing asked
  const auto kept = Study::open(fixture_->path).kept_drafts(std::string("ana"));
  QCOMPARE(kept.size(), 1u);
  QCOMPARE(kept[0].base_version, 1);
  QCOMPARE(kept[0].annotation.accepted, std::optional<bool>(false));

  BoxAnswer discard(QStringLiteral("restoreDraftsBox"), QMessageBox::Discard);
  openFixture();
  page = showClips(*window_, take);
  QVERIFY(page);
  QTRY_VERIFY_WITH_TIMEOUT(discard.answered(), kWaitMs);
  QVERIFY(!page->draft()->dirty());
  QVERIFY(isTheAnnotatedVersion(page->draft()->annotation(), kAnnotated));
  QVERIFY(Study::open(fixture_->path).kept_drafts().empty());
  QCOMPARE(versionsBy(fixture_->path, take, "ana").size(), 1u);
}

void DraftsTest::aVersionSavedElsewhereMeanwhileIsShownNotSilentlySuperseded() {
  const Id take = fixture_->first_take;
  openFixture();
  ClipsPage* page = showClips(*window_, take);
  QVERIFY(page);
  annotateWithKeys(page, kAnnotated);
  QTest::keyClick(page, Qt::Key_S, Qt::ControlModifier);
  page->timeline()->setFrame(kAnnotated + 3);
  QTest::keyClick(page, Qt::Key_C);  // ana's unsaved edit in the studio

  annotateElsewhere(fixture_->path, take, "ana", kAnnotated + 5);

  // Cancel: nothing stored, the draft stays.
  {
    BoxAnswer cancel(QStringLiteral("draftConflictBox"), QMessageBox::Cancel);
    QVERIFY(!page->save());
    QVERIFY(cancel.answered());
    QVERIFY2(cancel.text().contains(QStringLiteral("saved version 2")), qPrintable(cancel.text()));
    QVERIFY2(cancel.text().contains(QStringLiteral("started from version 1")),
             qPrintable(cancel.text()));
    QVERIFY2(cancel.text().contains(QStringLiteral("contact %1").arg(kAnnotated + 5)),
             qPrintable(cancel.text()));
  }
  QCOMPARE(versionsBy(fixture_->path, take, "ana").size(), 2u);
  QVERIFY(page->draft()->dirty());

  // Save mine after it: the other version stays in the history, mine comes after it.
  {
    BoxAnswer save(QStringLiteral("draftConflictBox"), QMessageBox::Save);
    QVERIFY(page->save());
    QVERIFY(save.answered());
  }
  auto versions = versionsBy(fixture_->path, take, "ana");
  QCOMPARE(versions.size(), 3u);
  QCOMPARE(versions[1].contact_frame, std::optional<int>(kAnnotated + 5));
  QCOMPARE(versions[2].contact_frame, std::optional<int>(kAnnotated + 3));
  QVERIFY(!page->draft()->dirty());

  // Use the saved one: the draft becomes the other version, nothing of mine is stored.
  QTest::keyClick(page, Qt::Key_X);
  annotateElsewhere(fixture_->path, take, "ana", kAnnotated + 6);
  {
    BoxAnswer theirs(QStringLiteral("draftConflictBox"), QMessageBox::Discard);
    QVERIFY(page->save());
    QVERIFY(theirs.answered());
  }
  versions = versionsBy(fixture_->path, take, "ana");
  QCOMPARE(versions.size(), 4u);
  QCOMPARE(page->draft()->annotation().contact_frame, std::optional<int>(kAnnotated + 6));
  QCOMPARE(page->draft()->base_version(), 4);
  QVERIFY(!page->draft()->dirty());
  QVERIFY(Study::open(fixture_->path).kept_drafts().empty());
}

int runCrashChild(const QString& study, Id take) {
  ClipsPage::setRememberedAnnotator(QStringLiteral("ana"));
  MainWindow window;
  window.resize(1300, 860);
  window.show();
  QSignalSpy opened(&window, &MainWindow::studyOpened);
  window.openStudy(study);
  if (!opened.wait(kWaitMs)) return 2;
  ClipsPage* page = showClips(window, take);
  if (!page) return 3;
  annotateWithKeys(page, kAnnotated);
  const std::filesystem::path file = study.toStdString();
  const bool kept = QTest::qWaitFor(
      [&] {
        const auto drafts = Study::open(file).kept_drafts(std::string("ana"));
        return drafts.size() == 1 && isTheAnnotatedVersion(drafts[0].annotation, kAnnotated);
      },
      kWaitMs);
  if (!kept) return 4;
  std::cout << "kept" << std::endl;
  // Until the test kills this process: nothing is saved, closed or flushed on the way out.
  return QApplication::exec();
}

}  // namespace pairlab::studio::testing
