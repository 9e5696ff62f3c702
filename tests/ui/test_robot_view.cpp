// Image tests of the VTK robot view. Needs an X server with GLX (run under
// xvfb-run -a -s "-screen 0 1280x1024x24"); Qt's offscreen platform cannot host QOpenGLWidget.
// Set MS_VIEW_SCREENSHOT to a .png path to keep the default render.

#include "io/project_file.hpp"
#include "ui/view3d/robot_view.hpp"

#include <QStandardPaths>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTest>

#include <cstdlib>
#include <memory>
#include <set>

#ifndef MS_RESOURCE_DIR
#error "MS_RESOURCE_DIR must name the resources folder"
#endif

namespace {

int colourDistance(QRgb a, QRgb b) {
  return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) +
         std::abs(qBlue(a) - qBlue(b));
}

// The background is a vertical gradient: a pixel's background is the left edge of its row,
// which the centred robot does not reach.
int foregroundPixels(const QImage& image, const QRect& region) {
  int count = 0;
  for (int y = region.top(); y <= region.bottom(); ++y) {
    const QRgb background = image.pixel(1, y);
    for (int x = region.left(); x <= region.right(); ++x)
      count += colourDistance(image.pixel(x, y), background) > 60 ? 1 : 0;
  }
  return count;
}

int distinctColours(const QImage& image) {
  std::set<QRgb> colours;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      colours.insert(image.pixel(x, y) & 0xffffffu);
  return static_cast<int>(colours.size());
}

// Pixels that differ by more than a small tolerance, and the box around them.
struct Difference {
  int count = 0;
  QRect box;
  QPointF centroid;
};

Difference difference(const QImage& a, const QImage& b) {
  Difference result;
  double sx = 0.0, sy = 0.0;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (colourDistance(a.pixel(x, y), b.pixel(x, y)) > 24) {
        ++result.count;
        result.box |= QRect(x, y, 1, 1);
        sx += x;
        sy += y;
      }
  if (result.count > 0) result.centroid = QPointF(sx / result.count, sy / result.count);
  return result;
}

// Centroid of the pixels close to the tool sphere's gold colour; (-1, -1) if there are none.
QPointF toolCentroid(const QImage& image, int* count) {
  double sx = 0.0, sy = 0.0;
  *count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      if (qRed(p) > 170 && qGreen(p) > 130 && qBlue(p) < 70 && qRed(p) - qGreen(p) < 70) {
        ++*count;
        sx += x;
        sy += y;
      }
    }
  return *count > 0 ? QPointF(sx / *count, sy / *count) : QPointF(-1.0, -1.0);
}

// The share of pixels that differ from the reference by more than anti-aliasing and the
// rasteriser's rounding do (a colour distance of 48 of 765).
double differingShare(const QImage& image, const QImage& reference) {
  if (image.size() != reference.size()) return 1.0;
  long differing = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      differing += colourDistance(image.pixel(x, y), reference.pixel(x, y)) > 48 ? 1 : 0;
  return static_cast<double>(differing) / (static_cast<double>(image.width()) * image.height());
}

// A render matches its reference when fewer than this share of its pixels differ.
constexpr double kReferenceTolerance = 0.004;

} // namespace

class TestRobotView : public QObject {
  Q_OBJECT

public:
  // Called by QTEST_MAIN before the QApplication exists.
  static void initMain() {
    setenv("QT_QPA_PLATFORM", "xcb", 0);
    setenv("QT_XCB_GL_INTEGRATION", "xcb_glx", 0);
    ms::ui::RobotView::setDefaultSurfaceFormat();
    QStandardPaths::setTestModeEnabled(true); // never the user's settings
  }

private slots:
  void initTestCase();
  void init();
  void cleanup();
  void noQt5InProcess();
  void drawsTheArm();
  void ellipsoidAppearsAtTheTool();
  void framesCanBeHidden();
  void taskIsDrawnAndCleared();
  void changingTheRobotRebuildsTheScene();
  void mouseOrbitsAndWheelZooms();
  void survivesANewContext();
  void matchesTheReferenceRenders();

private:
  QImage render();

  ms::Robot m_puma;
  ms::Robot m_stanford;
  Eigen::VectorXd m_q;
  std::unique_ptr<ms::ui::RobotView> m_view;
};

void TestRobotView::initTestCase() {
  const QString dir = QStringLiteral(MS_RESOURCE_DIR) + "/robots/";
  m_puma = ms::loadProject((dir + "puma560.json").toStdString()).robots.at(0);
  m_stanford = ms::loadProject((dir + "stanford.json").toStdString()).robots.at(0);
  m_q.resize(6);
  m_q << 0.0, -0.5, 0.5, 0.0, 0.6, 0.0;
}

void TestRobotView::init() {
  m_view = std::make_unique<ms::ui::RobotView>();
  m_view->resize(640, 480);
  m_view->setRobot(m_puma, m_q);
  QSignalSpy spy(m_view.get(), &ms::ui::RobotView::rendered);
  m_view->show();
  QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
  QVERIFY(spy.count() > 0 || spy.wait(5000));
}

void TestRobotView::cleanup() {
  m_view.reset();
}

QImage TestRobotView::render() {
  QImage image = m_view->renderImage().convertToFormat(QImage::Format_RGB32);
  QCoreApplication::processEvents();
  return image;
}

void TestRobotView::noQt5InProcess() {
  QFile maps("/proc/self/maps");
  QVERIFY(maps.open(QIODevice::ReadOnly));
  QVERIFY2(!maps.readAll().contains("libQt5"), "a Qt 5 library is loaded (VTK's Qt module?)");
}

void TestRobotView::drawsTheArm() {
  const QImage image = render();
  QCOMPARE(image.size(), QSize(640, 480) * m_view->devicePixelRatioF());
  if (const char* path = std::getenv("MS_VIEW_SCREENSHOT"))
    QVERIFY(image.save(QString::fromLocal8Bit(path)));

  const QRect centre(image.width() / 4, image.height() / 4, image.width() / 2, image.height() / 2);
  QVERIFY2(foregroundPixels(image, centre) > 2000, "nothing drawn around the centre");
  QVERIFY2(distinctColours(image) > 500, "too few colours: no shading?");
  // Fully opaque: the alpha channel is cleared to 1 after the blit.
  const QImage raw = m_view->renderImage();
  QCOMPARE(qAlpha(raw.pixel(2, 2)), 255);
  QCOMPARE(qAlpha(raw.pixel(raw.width() / 2, raw.height() / 2)), 255);
  // The robot is framed: the top rows are background.
  const QRect top(0, 0, image.width(), 4);
  QCOMPARE(foregroundPixels(image, top), 0);
}

void TestRobotView::ellipsoidAppearsAtTheTool() {
  QVERIFY(!m_view->ellipsoidVisible());
  const QImage before = render();
  int goldPixels = 0;
  const QPointF tool = toolCentroid(before, &goldPixels);
  QVERIFY2(goldPixels > 20, "the tool sphere is not visible");

  m_view->setEllipsoidVisible(true);
  QVERIFY(m_view->ellipsoidVisible());
  const QImage after = render();
  const Difference diff = difference(before, after);
  QVERIFY2(diff.count > 1000, qPrintable(QString("only %1 pixels changed").arg(diff.count)));
  const double reach = 0.25 * before.width();
  QVERIFY2(QLineF(diff.centroid, tool).length() < 0.15 * before.width(),
           "the ellipsoid is not centred on the tool");
  QVERIFY2(diff.box.width() < 2 * reach && diff.box.height() < 2 * reach,
           "the change is not local to the tool");

  m_view->setEllipsoidVisible(false);
  QCOMPARE(difference(before, render()).count, 0);
}

void TestRobotView::framesCanBeHidden() {
  QVERIFY(m_view->framesVisible());
  const QImage before = render();
  m_view->setFramesVisible(false);
  QVERIFY(!m_view->framesVisible());
  const QImage after = render();
  const Difference diff = difference(before, after);
  QVERIFY2(diff.count > 300, qPrintable(QString("only %1 pixels changed").arg(diff.count)));
  m_view->setFramesVisible(true);
  QCOMPARE(difference(before, render()).count, 0);
}

void TestRobotView::taskIsDrawnAndCleared() {
  const QImage before = render();
  ms::Task task;
  task.name = "line";
  for (int i = 0; i < 4; ++i) {
    ms::Waypoint w;
    w.position = Eigen::Vector3d(0.45, -0.3 + 0.2 * i, 0.1);
    task.waypoints.push_back(w);
  }
  m_view->setTask(task);
  QVERIFY(difference(before, render()).count > 300);
  m_view->setTask(ms::Task{});
  QCOMPARE(difference(before, render()).count, 0);
}

void TestRobotView::changingTheRobotRebuildsTheScene() {
  const QImage puma = render();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m_stanford.dof());
  q(2) = 0.5; // the prismatic joint, inside its limits
  m_view->setRobot(m_stanford, q);
  const QImage stanford = render();
  QVERIFY(difference(puma, stanford).count > 1000);
  const QRect centre(stanford.width() / 4, stanford.height() / 4, stanford.width() / 2,
                     stanford.height() / 2);
  QVERIFY(foregroundPixels(stanford, centre) > 1000);

  // Moving the joints without changing the robot keeps the camera and redraws the arm.
  Eigen::VectorXd moved = q;
  moved(0) = 0.8;
  m_view->setRobot(m_stanford, moved);
  QVERIFY(difference(stanford, render()).count > 300);

  m_view->setRobot(m_puma, m_q);
  m_view->resetCamera();
  QCOMPARE(difference(puma, render()).count, 0);
}

void TestRobotView::mouseOrbitsAndWheelZooms() {
  const QImage fitted = render();
  const QPoint centre(m_view->width() / 2, m_view->height() / 2);
  QTest::mousePress(m_view.get(), Qt::LeftButton, {}, centre);
  for (int step = 1; step <= 8; ++step)
    QTest::mouseMove(m_view.get(), centre + QPoint(10 * step, 0));
  QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, centre + QPoint(80, 0));
  const QImage orbited = render();
  QVERIFY2(difference(fitted, orbited).count > 1000, "dragging did not turn the camera");

  // New joint values for the same robot keep the user's camera.
  m_view->setRobot(m_puma, m_q);
  QCOMPARE(difference(orbited, render()).count, 0);

  QWheelEvent wheel(QPointF(centre), m_view->mapToGlobal(QPointF(centre)), QPoint(), QPoint(0, 240),
                    Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(m_view.get(), &wheel);
  const QImage zoomed = render();
  const QRect all(0, 0, zoomed.width(), zoomed.height());
  QVERIFY2(foregroundPixels(zoomed, all) > foregroundPixels(orbited, all),
           "the wheel did not zoom in");

  m_view->resetCamera();
  QCOMPARE(difference(fitted, render()).count, 0);
}

// Moving the widget to another window destroys its GL context and makes a new one.
void TestRobotView::survivesANewContext() {
  const QImage before = render();
  QWidget first, second;
  for (QWidget* window : {&first, &second}) {
    window->resize(640, 480);
    m_view->setParent(window);
    m_view->setGeometry(0, 0, 640, 480);
    window->show();
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(window));
    QCOMPARE(difference(before, render()).count, 0);
  }
  m_view->setParent(nullptr);
}

QTEST_MAIN(TestRobotView)
void TestRobotView::matchesTheReferenceRenders() {
  // Reference renders in tests/ui/baselines, made on this project's machines (Debian 12's Mesa
  // under Xvfb) with MS_UPDATE_BASELINES=1. Each case is also drawn with the second joint
  // moved by 0.1 rad, and that misplaced link must fail the same comparison.
  const QString folder = QStringLiteral(MS_SOURCE_DIR "/tests/ui/baselines/");
  const bool update = qEnvironmentVariableIsSet("MS_UPDATE_BASELINES");
  ms::Robot design = m_puma;
  design.joints[1].a *= 1.25; // a longer upper arm, drawn translucent over the robot
  struct Case {
    const char* name;
    bool ellipsoid, ghost;
  };
  for (const Case& c : {Case{"puma560-frames", false, false}, Case{"puma560-ellipsoid", true, false},
                        Case{"puma560-design-overlay", false, true}}) {
    const auto draw = [&](const Eigen::VectorXd& q) {
      m_view->setRobot(m_puma, q);
      m_view->setEllipsoidVisible(c.ellipsoid);
      if (c.ghost)
        m_view->setGhostRobot(design, q);
      else
        m_view->clearGhostRobot();
      m_view->resetCamera();
      return render();
    };
    const QImage image = draw(m_q);
    const QString file = folder + c.name + ".png";
    if (update) {
      QVERIFY2(image.save(file), qPrintable(file));
      qInfo("wrote %s", qPrintable(file));
      continue;
    }
    const QImage reference = QImage(file).convertToFormat(QImage::Format_RGB32);
    QVERIFY2(!reference.isNull(), qPrintable(file + " is missing (MS_UPDATE_BASELINES=1 makes it)"));
    const double share = differingShare(image, reference);
    Eigen::VectorXd moved = m_q;
    moved(1) += 0.1;
    const double misplaced = differingShare(draw(moved), reference);
    qInfo("%s: %.4f%% of the pixels differ; %.2f%% with the upper arm moved by 0.1 rad", c.name,
          100 * share, 100 * misplaced);
    if (share >= kReferenceTolerance)
      image.save(QDir::temp().filePath(QString(c.name) + "-actual.png"));
    QVERIFY2(share < kReferenceTolerance, c.name);
    QVERIFY2(misplaced >= kReferenceTolerance, c.name);
  }
  m_view->setEllipsoidVisible(false);
  m_view->clearGhostRobot();
}

#include "test_robot_view.moc"
