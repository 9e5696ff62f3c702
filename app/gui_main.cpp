// manipulator-studio: the desktop application.
//
//   manipulator-studio [PROJECT] [--screenshot OUT.png] [--language en|es]

#include "ui/window/main_window.hpp"
#include "ui/view3d/robot_view.hpp"

#include <QApplication>
#include <QCoreApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTimer>
#include <QTranslator>

#include <cstdio>
#include <string_view>

namespace {

/// VTK 9.1 from Debian renders through GLX only: use the xcb platform with GLX integration
/// unless the user chose otherwise.
void chooseGlxPlatform() {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "xcb");
  if (qEnvironmentVariableIsEmpty("QT_XCB_GL_INTEGRATION"))
    qputenv("QT_XCB_GL_INTEGRATION", "xcb_glx");
}

const QCommandLineOption kScreenshot(
    "screenshot", "Open the project, wait for the analysis, save a PNG of the window and exit.",
    "OUT.png");
const QCommandLineOption kLanguage(
    "language", "Language of the interface: en or es (default: system, or the menu's choice).",
    "CODE");

void describe(QCommandLineParser& parser) {
  parser.setApplicationDescription("Design serial robot manipulators for a task.");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("project", "Project file to open.", "[PROJECT]");
  parser.addOption(kScreenshot);
  parser.addOption(kLanguage);
}

} // namespace

int main(int argc, char** argv) {
  // Answered before QApplication, which needs a display: `--version` and `--help` work in a
  // terminal without one (packaging checks, scripts).
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") break;
    if (arg == "--version" || arg == "-v") {
      std::printf("manipulator-studio %s\n", MS_VERSION);
      return 0;
    }
    if (arg == "--help" || arg == "-h" || arg == "--help-all") {
      QCoreApplication core(argc, argv);
      QCoreApplication::setApplicationName("manipulator-studio");
      QCoreApplication::setApplicationVersion(MS_VERSION);
      QCommandLineParser parser;
      describe(parser);
      parser.process(core); // prints the help and exits
      return 0;
    }
  }
  chooseGlxPlatform();
  ms::ui::RobotView::setDefaultSurfaceFormat();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("ManipulatorStudio");
  QApplication::setApplicationName("manipulator-studio");
  QApplication::setApplicationDisplayName("Manipulator Studio");
  QApplication::setApplicationVersion(MS_VERSION);
  QApplication::setDesktopFileName("org.manipulatorstudio.ManipulatorStudio");
  QApplication::setWindowIcon(QIcon(":/icons/manipulator-studio.svg"));

  QCommandLineParser parser;
  describe(parser);
  parser.process(app);
  const QCommandLineOption& screenshot = kScreenshot;
  const QCommandLineOption& language = kLanguage;

  QString lang = parser.value(language);
  if (lang.isEmpty()) lang = QSettings().value("language", "system").toString();
  const QLocale locale = lang == "system" || lang.isEmpty() ? QLocale::system() : QLocale(lang);
  QLocale::setDefault(locale);
  QTranslator appTranslator, qtTranslator;
  if (appTranslator.load(locale, "manipulator-studio", "_", ":/i18n"))
    QApplication::installTranslator(&appTranslator);
  if (qtTranslator.load(locale, "qtbase", "_", QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
    QApplication::installTranslator(&qtTranslator);

  ms::ui::MainWindow window;
  // A screenshot is batch use: a file that cannot be opened is said on stderr and ends the
  // program, with no dialog waiting for a click.
  if (parser.isSet(screenshot)) window.setBatch(true);
  window.show();
  const QStringList args = parser.positionalArguments();
  // Work left by a crash is offered first, also when a project is named (the usual way back
  // into it); recovered, it is that project with the unsaved changes, so the file is not read.
  const bool recovered = !parser.isSet(screenshot) && window.offerRecovery();
  if (!args.isEmpty() && !recovered) {
    if (!window.openFile(args.first()) && parser.isSet(screenshot)) return 1;
  }

  if (parser.isSet(screenshot)) {
    const QString out = parser.value(screenshot);
    auto finish = [&window, out] {
      const bool ok = window.saveWindowScreenshot(out);
      std::fprintf(ok ? stdout : stderr,
                   ok ? "wrote %s\n" : "manipulator-studio: cannot write %s\n", qPrintable(out));
      window.document()->undoStack()->setClean();
      QApplication::exit(ok ? 0 : 1);
    };
    // Wait for the analysis of the opened project (and a couple of frames), at most 30 s.
    QObject::connect(&window, &ms::ui::MainWindow::analysisShown, &app,
                     [finish] { QTimer::singleShot(500, finish); });
    QTimer::singleShot(30000, &app, finish);
  }
  return QApplication::exec();
}
