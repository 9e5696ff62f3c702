#pragma once
/// \file
/// The 3D view of a robot: the robot scene (RobotScene, ui/view3d/robot_scene.hpp, VTK without
/// Qt) on a VtkHostWidget (the Qt 6 host of VTK rendering, ui/view3d/vtk_host_widget.hpp), with
/// the camera fit, the keys and the mouse. No VTK header is included here, so users of the
/// widget need not see VTK.
///
/// Before the QApplication is constructed, call RobotView::setDefaultSurfaceFormat() (or set an
/// equivalent QSurfaceFormat yourself): VTK needs an OpenGL 3.2 core profile context.

#include <QRectF>
#include "model/robot.hpp"
#include "model/task.hpp"
#include "workspace/workspace.hpp"

#include <Eigen/Core>

#include "ui/view3d/robot_scene.hpp"
#include "ui/view3d/vtk_host_widget.hpp"

#include <array>
#include <memory>
#include <vector>

namespace ms {
namespace ui {

/// Shows a serial robot as cylinders along its DH segments, its joints, tool point, DH frame
/// triads, the task's waypoints and path, and optionally the velocity manipulability ellipsoid.
/// The mouse orbits (left), pans (middle or shift+left) and zooms (right or wheel); the key R
/// resets the camera.
class RobotView : public VtkHostWidget {
  Q_OBJECT

public:
  explicit RobotView(QWidget* parent = nullptr);
  ~RobotView() override;

  /// VtkHostWidget::setDefaultSurfaceFormat(); call before constructing QApplication.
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
  /// The sampled workspace as points coloured by a quantity, with a colour bar; at most
  /// kMaxCloudPoints are drawn (every k-th point of a larger cloud). Undefined values are grey.
  /// The colours span the 2nd to 98th percentile of the drawn values (beyond: the end colours).
  void setWorkspaceCloud(const ms::WorkspaceCloud& cloud, const CloudDisplay& display);
  void clearWorkspaceCloud();
  static constexpr long kMaxCloudPoints = RobotScene::kMaxCloudPoints;
  /// Points drawn now (0 without a cloud).
  long workspacePointsShown() const;
  /// The range the colour bar spans (NaN without a cloud).
  std::array<double, 2> workspaceColourRange() const;
  /// The tool's path of a timed trajectory (its planned positions) as a green line over the
  /// waypoints' polyline; an empty list clears it.
  void setSweptPath(const std::vector<Eigen::Vector3d>& points);
  bool hasSweptPath() const;
  /// DH frame triads (x red, y green, z blue), drawn on top of the robot; default on.
  void setFramesVisible(bool on);
  /// Velocity manipulability ellipsoid at the tool point; default off.
  void setEllipsoidVisible(bool on);
  bool framesVisible() const;
  bool ellipsoidVisible() const;
  /// Shows or hides one layer of the scene, keeping its data (the frames and the ellipsoid
  /// have their own setters above, as the toolbar has buttons for them).
  void setLayerVisible(SceneLayer layer, bool on);
  /// The scene this widget hosts, for what the setters here do not cover.
  const RobotScene& scene() const;
  /// Fits everything into the view, looking at the scene from the front right and above.
  void resetCamera();
  /// Where the scene's bounding box (robot, design, task) falls in the view, in normalised view
  /// coordinates: [-1, 1] on both axes is the visible area; empty when nothing is drawn.
  QRectF sceneBoundsInView() const;

protected:
  void beforeRender() override;
  void sizeChanged() override;
  void interactionStarted() override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

} // namespace ui
} // namespace ms
