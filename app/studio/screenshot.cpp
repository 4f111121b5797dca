#include "app/studio/screenshot.h"

#include <QComboBox>
#include <QDir>
#include <QEventLoop>
#include <QFileInfo>
#include <QLineEdit>
#include <QPixmap>
#include <QTimer>

#include "app/studio/clips_page.h"
#include "app/studio/live_page.h"
#include "app/studio/live_view.h"
#include "app/studio/main_window.h"
#include "app/studio/session_page.h"
#include "app/studio/study_document.h"
#include "app/studio/take_model.h"
#include "app/studio/takes_page.h"
#include "app/studio/timeline.h"
#include "app/studio/train_page.h"

namespace pairlab::studio {
namespace {

// Spins the event loop until `done` says so, or the time runs out.
template <typename Done>
bool waitFor(Done done, int timeout_ms) {
  QEventLoop loop;
  QTimer poll;
  QTimer deadline;
  bool timed_out = false;
  QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
    if (done()) loop.quit();
  });
  QObject::connect(&deadline, &QTimer::timeout, &loop, [&] {
    timed_out = true;
    loop.quit();
  });
  deadline.setSingleShot(true);
  poll.start(10);
  deadline.start(timeout_ms);
  if (!done()) loop.exec();
  return !timed_out || done();
}

}  // namespace

QString takeScreenshot(MainWindow& window, const ScreenshotOptions& options) {
  window.resize(options.size);
  window.show();
  bool failed = false;
  QString failure;
  QObject::connect(&window, &MainWindow::studyFailed, &window,
                   [&](const QString&, const QString& message) {
                     failed = true;
                     failure = message;
                   });
  window.openStudy(options.study);
  if (!waitFor([&] { return failed || window.document() != nullptr; }, options.timeout_ms))
    return QStringLiteral("timed out opening %1").arg(options.study);
  if (failed) return failure;
  if (!window.showPage(options.page)) return QStringLiteral("no page '%1'").arg(options.page);

  if (auto* takes = window.page<TakesPage>(QStringLiteral("takes"));
      takes && options.page == QLatin1String("takes")) {
    if (!options.take.isEmpty()) {
      const auto take = window.document()->study().find_take(options.take.toStdString());
      if (!take || !takes->selectTake(take->id))
        return QStringLiteral("no take '%1' in %2").arg(options.take, options.study);
    }
    const bool any = takes->filterModel()->rowCount() > 0;
    if (any && !waitFor([&] { return takes->shownTakeId() != 0 && !takes->loading(); },
                        options.timeout_ms))
      return QStringLiteral("timed out loading the take");
    Timeline* timeline = takes->timeline();
    if (options.frame) {
      timeline->setFrame(*options.frame);
    } else if (!timeline->markers().empty()) {
      timeline->setFrame(timeline->markers().front().frame);
    } else {
      timeline->setFrame(timeline->frameCount() / 2);
    }
  }
  // Clips: the first take (or --take) at its contact frame, as it opens; Grid: with the
  // annotation marks read.
  if (auto* clips = window.page<ClipsPage>(QStringLiteral("clips"));
      clips && options.page == QLatin1String("clips")) {
    const bool any = !window.document()->snapshot().takes.empty();
    if (any && !waitFor([&] { return clips->shownTakeId() != 0 && !clips->loading(); },
                        options.timeout_ms))
      return QStringLiteral("timed out loading the clip");
    if (!options.take.isEmpty()) {
      const auto take = window.document()->study().find_take(options.take.toStdString());
      if (!take || !clips->selectTake(take->id))
        return QStringLiteral("no take '%1' in %2").arg(options.take, options.study);
      if (!waitFor([&] { return clips->shownTakeId() == take->id && !clips->loading(); },
                   options.timeout_ms))
        return QStringLiteral("timed out loading the clip");
    }
    if (options.frame) clips->timeline()->setFrame(*options.frame);
  }
  if (options.page == QLatin1String("grid"))
    waitFor([&] { return !window.document()->reviewsLoading(); }, options.timeout_ms);
  if (auto* session = window.page<SessionPage>(QStringLiteral("session"));
      session && options.page == QLatin1String("session")) {
    // The live view of the first pairing on the default (virtual) device, pre-flight done.
    waitFor([session] { return !session->listingDevices(); }, options.timeout_ms);
    session->beginSession();
    const auto ready = [session] {
      const auto& view = session->lastView();
      return view && view->preflight.ok() && !session->liveView()->depthImage().isNull() &&
             !session->liveView()->skeletonA().empty() && !session->liveView()->skeletonB().empty();
    };
    if (!waitFor([&] { return ready() || (!session->busy() && !session->sessionOpen()); },
                 options.timeout_ms) ||
        !ready())
      return QStringLiteral("timed out waiting for the live view of %1").arg(session->deviceUri());
  }
  // Train: the latest run's first test take (or --take) with the generated partner.
  if (auto* train = window.page<TrainPage>(QStringLiteral("train"));
      train && options.page == QLatin1String("train") && train->takeBox()->count() > 0) {
    if (!options.take.isEmpty()) {
      const int index = train->takeBox()->findText(options.take);
      if (index < 0)
        return QStringLiteral("no test take '%1' for the latest run").arg(options.take);
      train->takeBox()->setCurrentIndex(index);
    }
    train->showPlayback();
    if (!waitFor([&] { return train->playbackFrames() > 0; }, options.timeout_ms))
      return QStringLiteral("timed out generating the partner");
    if (options.frame) train->timeline()->setFrame(*options.frame);
  }
  // Live: the newest stored model against the first cell's virtual Kinect, watched only
  // (nothing is written), grabbed once the partner runs and, if it comes, a contact is forecast.
  auto* live = window.page<LivePage>(QStringLiteral("live"));
  const bool on_live = live && options.page == QLatin1String("live");
  if (on_live) {
    live->publishEdit()->setText(QStringLiteral("tcp://127.0.0.1:*"));
    if (!live->startLive(false))
      return QStringLiteral("no stored model to run live in %1").arg(options.study);
    const auto frames = [live] { return live->lastView() ? live->lastView()->stats.frames : 0LL; };
    if (!waitFor([&] { return frames() >= 30 || (!live->busy() && !live->running()); },
                 options.timeout_ms) ||
        frames() < 30)
      return QStringLiteral("timed out waiting for the live partner");
    // The grab follows the check at once: what the page shows is the view just tested.
    waitFor([] { return false; }, 200);
    const long long until = frames() + 150;  // ~5 s of sensor frames at most
    waitFor(
        [&] {
          const auto& view = live->lastView();
          return frames() >= until || (view && view->latest && view->latest->contact &&
                                       view->latest->contact->frames_ahead > 3);
        },
        options.timeout_ms);
  } else {
    // Let layouts settle and paint once before grabbing.
    waitFor([] { return false; }, 200);
  }
  const QPixmap shot = window.grab();
  if (on_live) {
    live->stopLive();
    waitFor([live] { return !live->busy(); }, options.timeout_ms);
  }
  QDir().mkpath(QFileInfo(options.output).absolutePath());
  if (!shot.save(options.output, "PNG"))
    return QStringLiteral("could not write %1").arg(options.output);
  return {};
}

}  // namespace pairlab::studio
