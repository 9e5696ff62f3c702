#include "ui/view3d/robot_view.hpp"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

#include <QKeyEvent>

#include <algorithm>

namespace ms {
namespace ui {

struct RobotView::Impl {
  RobotScene scene;
  // The camera shows the fit of resetCamera() and the user has not moved it since: a resize
  // fits again (the first fit may come before the widget has its final size).
  bool cameraFitted = false;
};

RobotView::RobotView(QWidget* parent) : VtkHostWidget(parent), d(std::make_unique<Impl>()) {
  d->scene.addTo(renderWindow());
  finishSetup(d->scene.interactiveRenderer());
}

RobotView::~RobotView() {
  releaseGraphics(); // while the scene's VTK objects still exist
}

void RobotView::setDefaultSurfaceFormat() {
  VtkHostWidget::setDefaultSurfaceFormat();
}

void RobotView::setRobot(const ms::Robot& robot, const Eigen::VectorXd& q) {
  if (d->scene.setRobot(robot, q)) resetCamera();
  requestRender();
}

void RobotView::setGhostRobot(const ms::Robot& robot, const Eigen::VectorXd& q) {
  d->scene.setGhostRobot(robot, q);
  requestRender();
}

void RobotView::clearGhostRobot() {
  if (!d->scene.layerHasContent(SceneLayer::Ghost)) return;
  d->scene.clearLayer(SceneLayer::Ghost);
  requestRender();
}

bool RobotView::hasGhostRobot() const {
  return d->scene.layerHasContent(SceneLayer::Ghost);
}

void RobotView::setTask(const ms::Task& task) {
  d->scene.setTask(task);
  requestRender();
}

void RobotView::setWorkspaceCloud(const ms::WorkspaceCloud& cloud, const CloudDisplay& display) {
  d->scene.setWorkspaceCloud(cloud, display);
  requestRender();
}

void RobotView::clearWorkspaceCloud() {
  d->scene.clearLayer(SceneLayer::WorkspaceCloud);
  requestRender();
}

long RobotView::workspacePointsShown() const {
  return d->scene.workspacePointsShown();
}

std::array<double, 2> RobotView::workspaceColourRange() const {
  return d->scene.workspaceColourRange();
}

void RobotView::setSweptPath(const std::vector<Eigen::Vector3d>& points) {
  d->scene.setSweptPath(points);
  requestRender();
}

bool RobotView::hasSweptPath() const {
  return d->scene.layerHasContent(SceneLayer::SweptPath);
}

void RobotView::setFramesVisible(bool on) {
  setLayerVisible(SceneLayer::Frames, on);
}

void RobotView::setEllipsoidVisible(bool on) {
  setLayerVisible(SceneLayer::Ellipsoid, on);
}

bool RobotView::framesVisible() const {
  return d->scene.layerVisible(SceneLayer::Frames);
}

bool RobotView::ellipsoidVisible() const {
  return d->scene.layerVisible(SceneLayer::Ellipsoid);
}

void RobotView::setLayerVisible(SceneLayer layer, bool on) {
  d->scene.setLayerVisible(layer, on);
  requestRender();
}

const RobotScene& RobotView::scene() const {
  return d->scene;
}

void RobotView::resetCamera() {
  d->scene.fitCamera(std::max(width(), 1) / static_cast<double>(std::max(height(), 1)));
  d->cameraFitted = true;
  requestRender();
}

QRectF RobotView::sceneBoundsInView() const {
  const auto b = d->scene.boundsInView();
  if (!b) return {};
  return QRectF(QPointF((*b)[0], (*b)[1]), QPointF((*b)[2], (*b)[3]));
}

void RobotView::beforeRender() {
  d->scene.prepareRender();
}

void RobotView::sizeChanged() {
  if (d->cameraFitted) resetCamera();
}

void RobotView::interactionStarted() {
  d->cameraFitted = false;
}

void RobotView::keyPressEvent(QKeyEvent* event) {
  // VTK's own reset ignores the view direction resetCamera() chooses.
  if (event->key() == Qt::Key_R && !(event->modifiers() & ~Qt::ShiftModifier)) {
    resetCamera();
    event->accept();
    return;
  }
  VtkHostWidget::keyPressEvent(event);
}

} // namespace ui
} // namespace ms
