#pragma once
/// \file
/// The 3D view of a robot: VTK rendering hosted in a Qt 6 QOpenGLWidget.
///
/// VTK draws into its own framebuffer (vtkGenericOpenGLRenderWindow on the widget's context);
/// paintGL() copies that image into the widget. See /work/shared/design/vtk-in-qt6.md. No VTK
/// header is included here, so users of the widget need not see VTK.
///
/// Before the QApplication is constructed, call RobotView::setDefaultSurfaceFormat() (or set an
/// equivalent QSurfaceFormat yourself): VTK needs an OpenGL 3.2 core profile context.

#include "model/robot.hpp"
#include "model/task.hpp"

#include <Eigen/Core>

#include <QImage>
#include <QOpenGLWidget>

#include <memory>

namespace ms {
namespace ui {

/// Shows a serial robot as cylinders along its DH segments, its joints, tool point, DH frame
/// triads, the task's waypoints and path, and optionally the velocity manipulability ellipsoid.
/// The mouse orbits (left), pans (middle or shift+left) and zooms (right or wheel); the key R
/// resets the camera.
class RobotView : public QOpenGLWidget {
  Q_OBJECT

public:
  explicit RobotView(QWidget* parent = nullptr);
  ~RobotView() override;

  /// Sets the process-wide default QSurfaceFormat VTK needs (OpenGL 3.2 core, double buffered,
  /// RGBA 8, depth 8, no stencil, no multisampling). Call before constructing QApplication.
  static void setDefaultSurfaceFormat();

  /// Shows the robot at joint values q (size robot.dof(); the caller guarantees a valid robot).
  /// The camera is fitted to the scene the first time and whenever the number of joints changes.
  void setRobot(const ms::Robot& robot, const Eigen::VectorXd& q);
  /// A second robot drawn translucent blue over the first, at joint values q (size
  /// robot.dof(); a valid robot), e.g. the best design of an optimisation over its template.
  void setGhostRobot(const ms::Robot& robot, const Eigen::VectorXd& q);
  void clearGhostRobot();
  bool hasGhostRobot() const;
  /// Waypoints as small spheres and the task path as a polyline; an empty task clears them.
  void setTask(const ms::Task& task);
  /// DH frame triads (x red, y green, z blue), drawn on top of the robot; default on.
  void setFramesVisible(bool on);
  /// Velocity manipulability ellipsoid at the tool point; default off.
  void setEllipsoidVisible(bool on);
  bool framesVisible() const;
  bool ellipsoidVisible() const;
  /// Fits everything into the view, looking at the scene from the front right and above.
  void resetCamera();
  /// Renders the current scene and returns the image (a grabFramebuffer() wrapper).
  QImage renderImage();

signals:
  /// Emitted (queued) after a frame was drawn into the widget.
  void rendered();

protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

} // namespace ui
} // namespace ms
