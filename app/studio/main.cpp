// pairlab-studio: the PairLab window.
//   pairlab-studio [STUDY]
//   pairlab-studio --screenshot PNG --open STUDY [--page takes] [--take KEY] [--frame N]
#include <QApplication>
#include <QCommandLineParser>
#include <QTextStream>
#include <memory>

#include "app/studio/main_window.h"
#include "app/studio/pages.h"
#include "app/studio/screenshot.h"
#include "app/studio/study_settings.h"
#include "schema/version.h"

namespace {
// --help and --version print and exit before any window exists: they must work without a
// display (over ssh, in CI), where a QApplication would abort.
bool onlyAsksForText(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const QString arg = QString::fromLocal8Bit(argv[i]);
    if (arg == "-h" || arg == "--help" || arg == "--help-all" || arg == "-?" || arg == "-v" ||
        arg == "--version")
      return true;
  }
  return false;
}

QString pageIds() {
  QStringList ids;
  for (const auto& entry : pairlab::studio::registeredPages()) ids << entry.id;
  return ids.join(QStringLiteral(", "));
}
}  // namespace

int main(int argc, char** argv) {
  std::unique_ptr<QCoreApplication> app;
  if (onlyAsksForText(argc, argv)) {
    app = std::make_unique<QCoreApplication>(argc, argv);
  } else {
    app = std::make_unique<QApplication>(argc, argv);
  }
  QCoreApplication::setOrganizationName(QStringLiteral("PairLab"));
  QCoreApplication::setApplicationName(QStringLiteral("studio"));
  QCoreApplication::setApplicationVersion(QString::fromStdString(pairlab::code_version()));
  pairlab::studio::keepSettingsPrivate();

  QCommandLineParser parser;
  parser.setApplicationDescription(
      QStringLiteral("PairLab Studio: a study file from participants and plan to annotation, "
                     "recording and training. Pages: %1.")
          .arg(pageIds()));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("study"), QStringLiteral("Study file to open."),
                               QStringLiteral("[study]"));
  const QCommandLineOption open({"o", "open"}, "Study file to open.", "study");
  const QCommandLineOption page({"p", "page"}, QStringLiteral("Page to show: %1.").arg(pageIds()),
                                "page");
  const QCommandLineOption screenshot("screenshot", "Render the window to a PNG and exit.", "png");
  const QCommandLineOption take("take", "With --screenshot: the take to show (key).", "key");
  const QCommandLineOption frame("frame", "With --screenshot: the frame to show.", "n");
  const QCommandLineOption size("size", "With --screenshot: window size WxH.", "WxH", "1400x820");
  parser.addOptions({open, page, screenshot, take, frame, size});
  parser.process(*app);

  QString study = parser.value(open);
  if (study.isEmpty() && !parser.positionalArguments().isEmpty())
    study = parser.positionalArguments().first();

  pairlab::studio::MainWindow window;
  QTextStream err(stderr);
  if (parser.isSet(screenshot)) {
    if (study.isEmpty()) {
      err << "pairlab-studio: --screenshot needs --open STUDY\n";
      return 1;
    }
    pairlab::studio::ScreenshotOptions options;
    options.output = parser.value(screenshot);
    options.study = study;
    if (parser.isSet(page)) options.page = parser.value(page);
    options.take = parser.value(take);
    if (parser.isSet(frame)) {
      bool ok = false;
      options.frame = parser.value(frame).toInt(&ok);
      if (!ok) {
        err << "pairlab-studio: --frame needs a number, got '" << parser.value(frame) << "'\n";
        return 1;
      }
    }
    const QStringList wh = parser.value(size).split('x');
    if (wh.size() != 2 || wh[0].toInt() <= 0 || wh[1].toInt() <= 0) {
      err << "pairlab-studio: --size needs WxH, got '" << parser.value(size) << "'\n";
      return 1;
    }
    options.size = QSize(wh[0].toInt(), wh[1].toInt());
    const QString problem = pairlab::studio::takeScreenshot(window, options);
    if (!problem.isEmpty()) {
      err << "pairlab-studio: " << problem << "\n";
      return 1;
    }
    return 0;
  }

  window.show();
  if (!study.isEmpty()) window.openStudy(study);
  if (parser.isSet(page)) window.showPage(parser.value(page));
  return app->exec();
}
