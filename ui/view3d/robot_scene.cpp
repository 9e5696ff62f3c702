#include "ui/view3d/robot_scene.hpp"

#include "kinematics/arm_geometry.hpp"

#include "kinematics/forward_kinematics.hpp"
#include "kinematics/jacobian.hpp"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkTubeFilter.h>

#include <Eigen/SVD>


#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <vector>

namespace ms {
namespace ui {

namespace {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Colour {
  double r, g, b;
};

// Palette chosen to contrast with the light grey background and with the red/green/blue triads.
constexpr Colour kBaseColour{0.30, 0.33, 0.38};
constexpr Colour kLinkColour{0.96, 0.58, 0.16};
constexpr Colour kRevoluteColour{0.24, 0.29, 0.37};
constexpr Colour kPrismaticColour{0.10, 0.56, 0.58};
constexpr Colour kToolColour{1.00, 0.82, 0.05};
constexpr Colour kWaypointColour{0.58, 0.27, 0.82};
constexpr Colour kPathColour{0.45, 0.22, 0.66};
constexpr Colour kEllipsoidColour{0.22, 0.50, 0.95};
constexpr Colour kGhostColour{0.16, 0.62, 0.86}; // the overlaid second robot (a design)
constexpr double kGhostOpacity = 0.55;
constexpr Colour kAxisColours[3] = {{0.88, 0.13, 0.13}, {0.12, 0.66, 0.20}, {0.13, 0.33, 0.94}};
constexpr Colour kBackgroundBottom{0.72, 0.75, 0.79};
constexpr Colour kBackgroundTop{0.95, 0.96, 0.97};

// Sizes of the glyphs as fractions of the robot's extent.
constexpr double kLinkRadius = 0.024;
constexpr double kJointRadius = 0.042;
constexpr double kJointLength = 0.11;
constexpr double kPrismaticWidth = 0.075;
constexpr double kPrismaticLength = 0.14;
constexpr double kBaseRadius = 0.10;
constexpr double kBaseHeight = 0.035;
constexpr double kToolRadius = 0.045;
constexpr double kTriadLength = 0.06;
constexpr double kTriadGrowth = 0.3; // per earlier triad at the same origin
constexpr double kWaypointRadius = 0.018;
constexpr double kMinWaypointRadius = 0.006;
constexpr double kPathShare = 0.3; // path tube radius / waypoint radius
// Beyond this many waypoints they are drawn as points and the path as a line: a sphere and a
// tube segment each would be millions of triangles for a software renderer.
constexpr std::size_t kGlyphedWaypoints = 2000;
constexpr double kEllipsoidRadius = 0.15;
// Share of the view's half-height (and half-width) the fitted scene may fill.
constexpr double kFitMargin = 0.9;

// Unit vector perpendicular to v (|v| = 1).
Vec3 perpendicular(const Vec3& v) {
  const Vec3 helper = std::abs(v.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return v.cross(helper).normalized();
}

// A rotation whose y column is `dir` (|dir| = 1): VTK's cylinder source lies along y.
Mat3 frameAlongY(const Vec3& dir) {
  Mat3 R;
  const Vec3 u = perpendicular(dir);
  R.col(0) = u;
  R.col(1) = dir;
  R.col(2) = u.cross(dir);
  return R;
}

// The affine map x -> R diag(scale) x + centre as a row-major VTK matrix.
void setPlacement(vtkActor* actor, const Mat3& R, const Vec3& scale, const Vec3& centre) {
  Eigen::Matrix<double, 4, 4, Eigen::RowMajor> m =
      Eigen::Matrix<double, 4, 4, Eigen::RowMajor>::Identity();
  m.topLeftCorner<3, 3>() = R * scale.asDiagonal();
  m.topRightCorner<3, 1>() = centre;
  actor->GetUserMatrix()->DeepCopy(m.data());
}

void applyColour(vtkProperty* property, const Colour& c) {
  property->SetColor(c.r, c.g, c.b);
  property->SetAmbient(0.12);
  property->SetDiffuse(0.85);
  property->SetSpecular(0.25);
  property->SetSpecularPower(30.0);
}

/// Actors that share one mapper and one look; reused from frame to frame. Each update calls
/// begin(), next() once per glyph and end(), which removes the actors no longer needed.
class ActorPool {
public:
  ActorPool(vtkRenderer* renderer, vtkPolyDataMapper* mapper, const Colour& colour,
            double opacity = 1.0)
      : m_renderer(renderer), m_mapper(mapper), m_colour(colour), m_opacity(opacity) {}

  void begin() { m_used = 0; }

  vtkActor* next() {
    if (m_used == m_actors.size()) {
      vtkNew<vtkActor> actor;
      actor->SetMapper(m_mapper);
      vtkNew<vtkMatrix4x4> matrix;
      actor->SetUserMatrix(matrix);
      applyColour(actor->GetProperty(), m_colour);
      actor->GetProperty()->SetOpacity(m_opacity);
      actor->SetVisibility(m_visible);
      m_renderer->AddActor(actor);
      m_actors.emplace_back(actor);
    }
    return m_actors[m_used++];
  }

  void end() {
    for (std::size_t i = m_used; i < m_actors.size(); ++i)
      m_renderer->RemoveActor(m_actors[i]);
    m_actors.resize(m_used);
  }

  void setVisible(bool on) {
    m_visible = on;
    for (auto& actor : m_actors)
      actor->SetVisibility(on);
  }

private:
  vtkRenderer* m_renderer;
  vtkPolyDataMapper* m_mapper;
  Colour m_colour;
  double m_opacity;
  bool m_visible = true;
  std::vector<vtkSmartPointer<vtkActor>> m_actors;
  std::size_t m_used = 0;
};

vtkSmartPointer<vtkPolyDataMapper> mapperFor(vtkPolyDataAlgorithm* source) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(source->GetOutputPort());
  return mapper;
}

/// The scene's length scale: the robot's size (1 m for a robot of no size).
double extentOf(const Robot& r) {
  const double size = lengthScale(r);
  return size > 1e-6 ? size : 1.0;
}

/// Cylinders along the arm's segments (core's armGeometry()) of `robot` at q (kinematics
/// already computed) and a glyph per joint, sized by the scene extent L.
void placeArm(const Robot& robot, const Eigen::VectorXd& q, const KinematicsData& kinematics,
              double L, ArmGeometry& arm, ActorPool& links, ActorPool& revoluteJoints,
              ActorPool& prismaticJoints) {
  armGeometry(robot, kinematics, q, 1e-6 * L, arm);
  links.begin();
  revoluteJoints.begin();
  prismaticJoints.begin();
  for (const ArmSegment& s : arm.segments) {
    const Vec3 delta = s.to - s.from;
    const double length = delta.norm();
    const double r = kLinkRadius * L;
    setPlacement(links.next(), frameAlongY(delta / length), Vec3(r, length, r),
                 0.5 * (s.from + s.to));
  }
  for (const JointBody& j : arm.joints) {
    if (j.revolute) {
      const double r = kJointRadius * L;
      setPlacement(revoluteJoints.next(), frameAlongY(j.axis), Vec3(r, kJointLength * L, r),
                   j.origin);
    } else {
      const double w = kPrismaticWidth * L;
      setPlacement(prismaticJoints.next(), j.frame, Vec3(w, w, kPrismaticLength * L), j.origin);
    }
  }
  links.end();
  revoluteJoints.end();
  prismaticJoints.end();
}

} // namespace

struct RobotScene::Impl {
  Impl();

  void fitCamera(double aspect);
  void applyVisibility();

  void layoutRobot();
  void layoutEllipsoid();
  void layoutTask();
  void layoutGhost();

  vtkNew<vtkRenderer> renderer; // robot, task and ellipsoid
  vtkNew<vtkRenderer> overlay;  // frame triads, drawn over the robot so joints do not hide them

  vtkNew<vtkCylinderSource> cylinderSource;
  vtkNew<vtkSphereSource> sphereSource;
  vtkNew<vtkCubeSource> cubeSource;
  vtkNew<vtkArrowSource> arrowSource;
  vtkSmartPointer<vtkPolyDataMapper> cylinderMapper = mapperFor(cylinderSource);
  vtkSmartPointer<vtkPolyDataMapper> sphereMapper = mapperFor(sphereSource);
  vtkSmartPointer<vtkPolyDataMapper> cubeMapper = mapperFor(cubeSource);
  vtkSmartPointer<vtkPolyDataMapper> arrowMapper = mapperFor(arrowSource);

  ActorPool bases{renderer, cylinderMapper, kBaseColour};
  ActorPool links{renderer, cylinderMapper, kLinkColour};
  ActorPool revoluteJoints{renderer, cylinderMapper, kRevoluteColour};
  ActorPool prismaticJoints{renderer, cubeMapper, kPrismaticColour};
  ActorPool tools{renderer, sphereMapper, kToolColour};
  ActorPool ellipsoids{renderer, sphereMapper, kEllipsoidColour, 0.35};
  // The waypoints, one actor whatever their number (an actor each took 4 minutes to draw
  // 100,000): spheres glyphed at each point up to kGlyphedWaypoints, points beyond.
  vtkNew<vtkPolyData> waypointCloud;
  vtkNew<vtkSphereSource> waypointSphere;
  vtkNew<vtkGlyph3DMapper> waypointGlyphs;
  vtkNew<vtkPolyDataMapper> waypointDots;
  vtkNew<vtkActor> waypointActor;
  ActorPool ghostLinks{renderer, cylinderMapper, kGhostColour, kGhostOpacity};
  ActorPool ghostRevolute{renderer, cylinderMapper, kGhostColour, kGhostOpacity};
  ActorPool ghostPrismatic{renderer, cubeMapper, kGhostColour, kGhostOpacity};
  ActorPool ghostTool{renderer, sphereMapper, kGhostColour, kGhostOpacity};
  std::array<ActorPool, 3> axes{ActorPool{overlay, arrowMapper, kAxisColours[0]},
                                ActorPool{overlay, arrowMapper, kAxisColours[1]},
                                ActorPool{overlay, arrowMapper, kAxisColours[2]}};
  vtkNew<vtkTubeFilter> pathTube;
  vtkNew<vtkPolyDataMapper> pathMapper; // the tube, or the polyline of a long task
  vtkNew<vtkPolyData> pathLine;
  vtkNew<vtkActor> pathActor;
  // The timed path's tool positions.
  vtkNew<vtkPolyData> swept;
  vtkNew<vtkPolyDataMapper> sweptMapper;
  vtkNew<vtkActor> sweptActor;
  // The sampled workspace: points coloured through the lookup table, with a colour bar.
  vtkNew<vtkPolyData> cloud;
  vtkNew<vtkPolyDataMapper> cloudMapper;
  vtkNew<vtkActor> cloudActor;
  vtkNew<vtkLookupTable> cloudColours;
  vtkNew<vtkScalarBarActor> colourBar;
  long cloudShown = 0;
  std::array<double, 2> cloudRange{std::numeric_limits<double>::quiet_NaN(),
                                   std::numeric_limits<double>::quiet_NaN()};

  Robot robot;
  Eigen::VectorXd q;
  KinematicsData kinematics;
  bool hasRobot = false;
  Robot ghost; // a second robot drawn translucent over the first (e.g. an optimised design)
  Eigen::VectorXd ghostQ;
  KinematicsData ghostKinematics;
  bool hasGhost = false;
  double extent = 1.0;
  ArmGeometry arm; // scratch of placeArm()
  Task task;
  std::array<bool, kSceneLayers.size()> visible{true, true, false, true, true, true, true};
  bool pathShown = false;  // the task has a polyline (two distinct waypoints or more)
  bool sweptShown = false; // the swept path has a line
  bool visibleLayer(SceneLayer l) const { return visible[static_cast<std::size_t>(l)]; }
};

RobotScene::Impl::Impl() {
  overlay->SetLayer(1);
  overlay->SetInteractive(0);
  overlay->SetActiveCamera(renderer->GetActiveCamera());

  renderer->GradientBackgroundOn();
  renderer->SetBackground(kBackgroundBottom.r, kBackgroundBottom.g, kBackgroundBottom.b);
  renderer->SetBackground2(kBackgroundTop.r, kBackgroundTop.g, kBackgroundTop.b);
  // The triads poke out of the robot's bounds, which alone set the clipping range.
  renderer->SetClippingRangeExpansion(0.2);

  cylinderSource->SetRadius(1.0);
  cylinderSource->SetHeight(1.0);
  cylinderSource->SetResolution(40);
  sphereSource->SetRadius(1.0);
  sphereSource->SetThetaResolution(48);
  sphereSource->SetPhiResolution(32);
  arrowSource->SetTipResolution(24);
  arrowSource->SetShaftResolution(16);
  arrowSource->SetTipLength(0.3);
  arrowSource->SetTipRadius(0.11);
  arrowSource->SetShaftRadius(0.045);

  waypointSphere->SetRadius(1.0);
  waypointSphere->SetThetaResolution(16);
  waypointSphere->SetPhiResolution(12);
  waypointGlyphs->SetSourceConnection(waypointSphere->GetOutputPort());
  waypointGlyphs->SetInputData(waypointCloud);
  waypointGlyphs->SetScaleModeToNoDataScaling(); // one size, set as the scale factor
  waypointDots->SetInputData(waypointCloud);
  waypointActor->SetMapper(waypointGlyphs);
  applyColour(waypointActor->GetProperty(), kWaypointColour);
  waypointActor->GetProperty()->SetPointSize(5.0f);
  waypointActor->GetProperty()->SetRenderPointsAsSpheres(true);
  waypointActor->VisibilityOff();
  renderer->AddActor(waypointActor);

  pathTube->SetNumberOfSides(16);
  pathTube->CappingOn();
  pathTube->SetInputData(pathLine);
  pathMapper->SetInputConnection(pathTube->GetOutputPort());
  pathActor->SetMapper(pathMapper);
  applyColour(pathActor->GetProperty(), kPathColour);
  pathActor->VisibilityOff();
  renderer->AddActor(pathActor);

  ellipsoids.setVisible(false);

  sweptMapper->SetInputData(swept);
  sweptActor->SetMapper(sweptMapper);
  sweptActor->GetProperty()->SetColor(0.10, 0.65, 0.30);
  sweptActor->GetProperty()->SetLineWidth(3.0f);
  sweptActor->GetProperty()->SetLighting(false);
  sweptActor->VisibilityOff();
  renderer->AddActor(sweptActor);

  cloudColours->SetHueRange(0.667, 0.0); // blue (low) to red (high)
  cloudColours->SetNanColor(0.55, 0.55, 0.55, 1.0);
  cloudColours->SetNumberOfTableValues(256);
  cloudColours->Build();
  cloudMapper->SetInputData(cloud);
  cloudMapper->SetLookupTable(cloudColours);
  cloudMapper->SetScalarModeToUsePointData();
  cloudMapper->ScalarVisibilityOn();
  cloudMapper->UseLookupTableScalarRangeOn();
  cloudActor->SetMapper(cloudMapper);
  cloudActor->GetProperty()->SetPointSize(2.0f);
  cloudActor->GetProperty()->SetLighting(false);
  cloudActor->VisibilityOff();
  renderer->AddActor(cloudActor);
  colourBar->SetLookupTable(cloudColours);
  colourBar->SetNumberOfLabels(5);
  colourBar->SetMaximumWidthInPixels(90);
  colourBar->SetPosition(0.88, 0.08);
  colourBar->SetWidth(0.1);
  colourBar->SetHeight(0.6);
  for (vtkTextProperty* t : {colourBar->GetTitleTextProperty(), colourBar->GetLabelTextProperty()}) {
    t->SetColor(0.1, 0.1, 0.12);
    t->ShadowOff();
    t->ItalicOff();
  }
  colourBar->VisibilityOff();
  renderer->AddViewProp(colourBar);
}

void RobotScene::Impl::fitCamera(double aspect) {
  double b[6];
  renderer->ComputeVisiblePropBounds(b);
  if (b[0] > b[1]) {
    b[0] = b[2] = b[4] = -0.5;
    b[1] = b[3] = b[5] = 0.5;
  }
  std::array<Vec3, 8> corners;
  for (int i = 0; i < 8; ++i)
    corners[i] = Vec3(b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)]);

  // Looking from the front right and above; z (the base's up in most robots) is up.
  const Vec3 forward = -Vec3(1.0, -1.35, 0.75).normalized();
  const Vec3 right = forward.cross(Vec3::UnitZ()).normalized();
  const Vec3 up = right.cross(forward);
  vtkCamera* camera = renderer->GetActiveCamera();
  const double tanV =
      kFitMargin * std::tan(0.5 * camera->GetViewAngle() * std::numbers::pi / 180.0);
  const double tanH = tanV * aspect;

  // The smallest distance at which every corner of the bounds is inside the view frustum; the
  // second pass re-centres on the projected box, which perspective shifts off the box centre.
  Vec3 centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  double distance = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    distance = 0.0;
    for (const Vec3& corner : corners) {
      const Vec3 p = corner - centre;
      const double depth = p.dot(forward);
      distance = std::max({distance, std::abs(p.dot(right)) / tanH - depth,
                           std::abs(p.dot(up)) / tanV - depth, 1e-3 - depth});
    }
    double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
    for (const Vec3& corner : corners) {
      const Vec3 p = corner - centre;
      const double depth = distance + p.dot(forward);
      minX = std::min(minX, p.dot(right) / depth);
      maxX = std::max(maxX, p.dot(right) / depth);
      minY = std::min(minY, p.dot(up) / depth);
      maxY = std::max(maxY, p.dot(up) / depth);
    }
    if (pass == 0) centre += distance * (0.5 * (minX + maxX) * right + 0.5 * (minY + maxY) * up);
  }
  const Vec3 eye = centre - distance * forward;
  camera->SetFocalPoint(centre.data());
  camera->SetPosition(eye.data());
  camera->SetViewUp(up.data());
  renderer->ResetCameraClippingRange(b);
}

void RobotScene::Impl::layoutRobot() {
  forwardKinematics(robot, q, kinematics);
  const double L = extent;
  const double minLength = 1e-6 * L;
  const int n = robot.dof();
  const auto& frames = kinematics.frames;

  placeArm(robot, q, kinematics, L, arm, links, revoluteJoints, prismaticJoints);

  bases.begin();
  const Vec3 baseUp = frames[0].linear().col(2);
  setPlacement(bases.next(), frameAlongY(baseUp), Vec3(kBaseRadius, kBaseHeight, kBaseRadius) * L,
               frames[0].translation() - 0.5 * kBaseHeight * L * baseUp);
  bases.end();

  tools.begin();
  const double toolRadius = kToolRadius * L;
  setPlacement(tools.next(), Mat3::Identity(), Vec3::Constant(toolRadius),
               kinematics.tool.translation());
  tools.end();

  for (auto& pool : axes)
    pool.begin();
  std::vector<Vec3> triadOrigins;
  auto addTriad = [&](const Eigen::Isometry3d& frame) {
    const Vec3 origin = frame.translation();
    // DH frames often share an origin. Equal arrows on one ray would z-fight; each further
    // triad at the same point is drawn larger, so the smaller tips still show through.
    const auto sharing =
        std::count_if(triadOrigins.begin(), triadOrigins.end(),
                      [&](const Vec3& o) { return (o - origin).norm() < minLength; });
    triadOrigins.push_back(origin);
    const double grow = 1.0 + kTriadGrowth * static_cast<double>(std::min<long>(sharing, 3));
    const Vec3 size = Vec3::Constant(kTriadLength * grow * L);
    const Mat3& R = frame.linear();
    // The arrow source points along x; these rotations turn x onto the frame's x, y and z.
    Mat3 toY, toZ;
    toY << R.col(1), -R.col(0), R.col(2);
    toZ << R.col(2), R.col(1), -R.col(0);
    setPlacement(axes[0].next(), R, size, origin);
    setPlacement(axes[1].next(), toY, size, origin);
    setPlacement(axes[2].next(), toZ, size, origin);
  };
  for (int i = 0; i <= n; ++i)
    addTriad(frames[i]);
  if (!robot.tool.isApprox(Eigen::Isometry3d::Identity())) addTriad(kinematics.tool);
  for (auto& pool : axes)
    pool.end();

  layoutEllipsoid();
  layoutGhost();
}

void RobotScene::Impl::layoutGhost() {
  if (!hasGhost) {
    for (ActorPool* pool : {&ghostLinks, &ghostRevolute, &ghostPrismatic, &ghostTool}) {
      pool->begin();
      pool->end();
    }
    return;
  }
  forwardKinematics(ghost, ghostQ, ghostKinematics);
  const double L = extent;
  placeArm(ghost, ghostQ, ghostKinematics, L, arm, ghostLinks, ghostRevolute, ghostPrismatic);
  ghostTool.begin();
  setPlacement(ghostTool.next(), Mat3::Identity(), Vec3::Constant(kToolRadius * L),
               ghostKinematics.tool.translation());
  ghostTool.end();
}

void RobotScene::Impl::layoutEllipsoid() {
  ellipsoids.begin();
  Jacobian J;
  geometricJacobian(robot, kinematics, J);
  const Eigen::MatrixXd Jv = J.topRows<3>();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jv, Eigen::ComputeFullU);
  const Eigen::VectorXd& sigma = svd.singularValues();
  if (sigma.size() > 0 && sigma(0) > 1e-12) {
    const double scale = kEllipsoidRadius * extent / sigma(0);
    // A flat ellipsoid would make the normal matrix singular; keep a sliver of thickness.
    const double minRadius = 0.01 * kEllipsoidRadius * extent;
    Vec3 radii;
    for (int k = 0; k < 3; ++k)
      radii(k) = std::max(k < sigma.size() ? sigma(k) * scale : 0.0, minRadius);
    Mat3 U = svd.matrixU();
    if (U.determinant() < 0) U.col(2) = -U.col(2);
    setPlacement(ellipsoids.next(), U, radii, kinematics.tool.translation());
  }
  ellipsoids.end();
}

void RobotScene::Impl::layoutTask() {
  const std::vector<Waypoint>& wps = task.waypoints;
  // Robot-sized glyphs, but small enough to tell closely spaced waypoints apart (down to a
  // floor that keeps them visible at the fitted zoom).
  double spacing = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < wps.size(); ++i) {
    const double gap = (wps[i].position - wps[i - 1].position).norm();
    if (gap > 1e-9 * extent) spacing = std::min(spacing, gap);
  }
  const double radius =
      std::clamp(0.35 * spacing, kMinWaypointRadius * extent, kWaypointRadius * extent);

  vtkNew<vtkPoints> centres;
  vtkNew<vtkCellArray> dots;
  vtkNew<vtkPoints> points; // the polyline, without repeated points
  Vec3 last = Vec3::Zero();
  for (const Waypoint& waypoint : wps) {
    const Vec3& p = waypoint.position;
    const vtkIdType id = centres->InsertNextPoint(p.x(), p.y(), p.z());
    dots->InsertNextCell(1, &id);
    // The tube filter cannot orient a segment between repeated points.
    if (points->GetNumberOfPoints() == 0 || (p - last).norm() > 1e-9 * extent)
      points->InsertNextPoint(p.x(), p.y(), p.z());
    last = p;
  }
  waypointCloud->SetPoints(centres);
  waypointCloud->SetVerts(dots);
  waypointCloud->Modified();
  const bool glyphs = wps.size() <= kGlyphedWaypoints;
  waypointGlyphs->SetScaleFactor(radius);
  waypointActor->SetMapper(glyphs ? static_cast<vtkMapper*>(waypointGlyphs.Get())
                                  : static_cast<vtkMapper*>(waypointDots.Get()));

  const vtkIdType count = points->GetNumberOfPoints();
  pathShown = count >= 2;
  if (!pathShown) {
    applyVisibility();
    return;
  }
  std::vector<vtkIdType> ids(static_cast<std::size_t>(count));
  std::iota(ids.begin(), ids.end(), vtkIdType{0});
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(count, ids.data());
  pathLine->Initialize();
  pathLine->SetPoints(points);
  pathLine->SetLines(lines);
  pathTube->SetRadius(kPathShare * radius);
  if (glyphs)
    pathMapper->SetInputConnection(pathTube->GetOutputPort());
  else
    pathMapper->SetInputData(pathLine);
  pathActor->GetProperty()->SetLineWidth(2.0f);
  applyVisibility();
}

void RobotScene::Impl::applyVisibility() {
  const bool robotOn = hasRobot && visibleLayer(SceneLayer::Robot);
  for (ActorPool* pool : {&bases, &links, &revoluteJoints, &prismaticJoints, &tools})
    pool->setVisible(robotOn);
  for (auto& pool : axes)
    pool.setVisible(hasRobot && visibleLayer(SceneLayer::Frames));
  ellipsoids.setVisible(hasRobot && visibleLayer(SceneLayer::Ellipsoid));
  for (ActorPool* pool : {&ghostLinks, &ghostRevolute, &ghostPrismatic, &ghostTool})
    pool->setVisible(hasGhost && visibleLayer(SceneLayer::Ghost));
  waypointActor->SetVisibility(!task.waypoints.empty() && visibleLayer(SceneLayer::Task));
  pathActor->SetVisibility(pathShown && visibleLayer(SceneLayer::Task));
  sweptActor->SetVisibility(sweptShown && visibleLayer(SceneLayer::SweptPath));
  const bool cloudOn = cloudShown > 0 && visibleLayer(SceneLayer::WorkspaceCloud);
  cloudActor->SetVisibility(cloudOn);
  colourBar->SetVisibility(cloudOn);
}


std::string_view sceneLayerName(SceneLayer layer) {
  switch (layer) {
  case SceneLayer::Robot: return "robot";
  case SceneLayer::Frames: return "frames";
  case SceneLayer::Ellipsoid: return "ellipsoid";
  case SceneLayer::Ghost: return "ghost";
  case SceneLayer::Task: return "task";
  case SceneLayer::SweptPath: return "swept-path";
  case SceneLayer::WorkspaceCloud: return "workspace-cloud";
  }
  return "?";
}

RobotScene::RobotScene() : d(std::make_unique<Impl>()) {
  d->applyVisibility();
}

RobotScene::~RobotScene() = default;

void RobotScene::addTo(vtkRenderWindow* window) {
  window->SetNumberOfLayers(2);
  window->AddRenderer(d->renderer);
  window->AddRenderer(d->overlay);
}

vtkRenderer* RobotScene::interactiveRenderer() const {
  return d->renderer;
}

bool RobotScene::setRobot(const Robot& robot, const Eigen::VectorXd& q) {
  const bool fit = !d->hasRobot || robot.dof() != d->robot.dof();
  const double oldExtent = d->extent;
  d->robot = robot;
  d->q = q;
  d->hasRobot = true;
  d->extent = extentOf(robot);
  d->layoutRobot();
  if (d->extent != oldExtent) d->layoutTask();
  d->applyVisibility();
  return fit;
}

bool RobotScene::hasRobot() const {
  return d->hasRobot;
}

void RobotScene::setGhostRobot(const Robot& robot, const Eigen::VectorXd& q) {
  d->ghost = robot;
  d->ghostQ = q;
  d->hasGhost = true;
  d->layoutGhost();
  d->applyVisibility();
}

void RobotScene::setTask(const Task& task) {
  d->task = task;
  d->layoutTask();
}

void RobotScene::setWorkspaceCloud(const WorkspaceCloud& c, const CloudDisplay& display) {
  const long n = c.size();
  const int k = std::clamp(display.quantity, 0, kWorkspaceQuantities - 1);
  const bool section = display.sectionAxis >= 0 && display.sectionAxis <= 2 &&
                       display.sectionThickness > 0.0;
  const auto layer = [&](double v) {
    return static_cast<long long>(std::floor(v / display.sectionThickness));
  };
  const long long wanted = section ? layer(display.sectionCoordinate) : 0;
  std::vector<long> chosen;
  for (long i = 0; i < n; ++i)
    if (!section ||
        layer(c.xyz[static_cast<std::size_t>(3 * i + display.sectionAxis)]) == wanted)
      chosen.push_back(i);
  const long stride = std::max<long>(1, (static_cast<long>(chosen.size()) + kMaxCloudPoints - 1) /
                                            kMaxCloudPoints);
  vtkNew<vtkPoints> points;
  vtkNew<vtkFloatArray> scalars;
  scalars->SetName(std::string(workspaceQuantityName(k)).c_str());
  std::vector<float> finite;
  for (std::size_t j = 0; j < chosen.size(); j += static_cast<std::size_t>(stride)) {
    const long i = chosen[j];
    const float* p = c.xyz.data() + 3 * i;
    points->InsertNextPoint(p[0], p[1], p[2]);
    float v = c.values[static_cast<std::size_t>(i * kWorkspaceQuantities + k)];
    if (display.logScale && !(v > 0.0f)) v = std::numeric_limits<float>::quiet_NaN();
    scalars->InsertNextValue(v);
    if (std::isfinite(v)) finite.push_back(v);
  }
  // The colours span the 2nd to 98th percentile: one huge CN must not wash out the rest.
  double lo = 0.0, hi = 1.0;
  if (!finite.empty()) {
    const auto at = [&](double f) {
      auto nth = finite.begin() + static_cast<long>(f * static_cast<double>(finite.size() - 1));
      std::nth_element(finite.begin(), nth, finite.end());
      return static_cast<double>(*nth);
    };
    lo = at(0.02);
    hi = at(0.98);
  }
  if (!(hi > lo)) hi = lo > 0.0 ? 1.001 * lo : lo + 1.0; // one value: a range around it
  // An infinite value (CN at a singularity) takes the top colour.
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    if (std::isinf(scalars->GetValue(i)))
      scalars->SetValue(i, static_cast<float>(scalars->GetValue(i) > 0 ? hi : lo));
  vtkNew<vtkCellArray> verts;
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    verts->InsertNextCell(1, &i);
  d->cloud->SetPoints(points);
  d->cloud->SetVerts(verts);
  d->cloud->GetPointData()->SetScalars(scalars);
  d->cloudColours->SetScale(display.logScale ? VTK_SCALE_LOG10 : VTK_SCALE_LINEAR);
  d->cloudColours->SetTableRange(lo, hi);
  d->cloudColours->Build();
  d->colourBar->SetTitle(
      (std::string(workspaceQuantityName(k)) + (display.logScale ? " (log)" : "")).c_str());
  d->cloudShown = points->GetNumberOfPoints();
  d->cloudRange = {lo, hi};
  d->cloud->Modified();
  d->applyVisibility();
}

long RobotScene::workspacePointsShown() const {
  return d->cloudShown;
}

std::array<double, 2> RobotScene::workspaceColourRange() const {
  return d->cloudRange;
}

void RobotScene::setSweptPath(const std::vector<Eigen::Vector3d>& points) {
  vtkNew<vtkPoints> p;
  for (const Eigen::Vector3d& x : points)
    p->InsertNextPoint(x.x(), x.y(), x.z());
  vtkNew<vtkCellArray> line;
  if (points.size() >= 2) {
    std::vector<vtkIdType> ids(points.size());
    std::iota(ids.begin(), ids.end(), vtkIdType{0});
    line->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  d->swept->SetPoints(p);
  d->swept->SetLines(line);
  d->swept->Modified();
  d->sweptShown = points.size() >= 2;
  d->applyVisibility();
}

void RobotScene::clearLayer(SceneLayer layer) {
  switch (layer) {
  case SceneLayer::Robot:
  case SceneLayer::Frames:
  case SceneLayer::Ellipsoid:
    if (!d->hasRobot) return;
    d->hasRobot = false;
    for (ActorPool* pool : {&d->bases, &d->links, &d->revoluteJoints, &d->prismaticJoints,
                            &d->tools, &d->ellipsoids, &d->axes[0], &d->axes[1], &d->axes[2]}) {
      pool->begin();
      pool->end();
    }
    break;
  case SceneLayer::Ghost:
    if (!d->hasGhost) return;
    d->hasGhost = false;
    d->layoutGhost();
    break;
  case SceneLayer::Task: setTask(Task{}); return;
  case SceneLayer::SweptPath: setSweptPath({}); return;
  case SceneLayer::WorkspaceCloud:
    d->cloudShown = 0;
    d->cloudRange = {std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::quiet_NaN()};
    break;
  }
  d->applyVisibility();
}

bool RobotScene::layerHasContent(SceneLayer layer) const {
  switch (layer) {
  case SceneLayer::Robot:
  case SceneLayer::Frames:
  case SceneLayer::Ellipsoid: return d->hasRobot;
  case SceneLayer::Ghost: return d->hasGhost;
  case SceneLayer::Task: return !d->task.waypoints.empty();
  case SceneLayer::SweptPath: return d->sweptShown;
  case SceneLayer::WorkspaceCloud: return d->cloudShown > 0;
  }
  return false;
}

void RobotScene::setLayerVisible(SceneLayer layer, bool on) {
  d->visible[static_cast<std::size_t>(layer)] = on;
  d->applyVisibility();
}

bool RobotScene::layerVisible(SceneLayer layer) const {
  return d->visibleLayer(layer);
}

void RobotScene::fitCamera(double aspect) {
  d->fitCamera(aspect);
}

void RobotScene::prepareRender() {
  d->renderer->ResetCameraClippingRange();
}

std::optional<std::array<double, 4>> RobotScene::boundsInView() const {
  double b[6];
  d->renderer->ComputeVisiblePropBounds(b);
  if (b[0] > b[1]) return std::nullopt;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (int i = 0; i < 8; ++i) {
    d->renderer->SetWorldPoint(b[i & 1], b[2 + ((i >> 1) & 1)], b[4 + ((i >> 2) & 1)], 1.0);
    d->renderer->WorldToView();
    double v[3];
    d->renderer->GetViewPoint(v);
    x0 = std::min(x0, v[0]), x1 = std::max(x1, v[0]), y0 = std::min(y0, v[1]), y1 = std::max(y1, v[1]);
  }
  return std::array<double, 4>{x0, y0, x1, y1};
}

} // namespace ui
} // namespace ms
