#pragma once
/// \file
/// The robot scene: what the 3D view draws, as VTK renderers, apart from any Qt widget. It has
/// no Qt type in its interface and includes no VTK header here, so it can be rendered into the
/// widget's window (RobotView, ui/view3d/robot_view.hpp) or into an offscreen VTK window of its
/// own (the reference-render tests), and new bodies (the workcell, link bodies) are one more
/// layer.
///
/// The scene is a set of layers keyed by SceneLayer. Each layer holds its data (the robot and
/// its configuration, the task, a cloud, ...) and a visibility; a hidden layer keeps its data,
/// and a layer without data draws nothing whatever its visibility.
///
///     RobotScene scene;
///     scene.addTo(window);                 // its two renderers, layered (triads on top)
///     scene.setRobot(robot, q);
///     scene.setLayerVisible(SceneLayer::Frames, false);
///     scene.fitCamera(width / double(height));

#include "model/robot.hpp"
#include "model/task.hpp"
#include "workspace/workspace.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

class vtkRenderWindow;
class vtkRenderer;

namespace ms {
namespace ui {

/// How a sampled workspace (workspace/workspace.hpp) is drawn: its points coloured by one
/// quantity, optionally only one layer of cells (a section).
struct CloudDisplay {
  int quantity = kWorkspaceInverseCn; ///< 0 .. kWorkspaceQuantities - 1 (kWorkspaceCriteria)
  bool logScale = false;   ///< colours on a log10 scale (non-positive values grey)
  int sectionAxis = -1;    ///< -1: every point; 0, 1, 2: the layer at sectionCoordinate on x, y, z
  double sectionCoordinate = 0.0; ///< [m]
  double sectionThickness = 0.0;  ///< [m]: the layer is the cells floor(c / thickness)
};

/// The layers of the scene.
enum class SceneLayer {
  Robot,          ///< the arm: base, links, joints, tool point
  Frames,         ///< the robot's DH frame triads, drawn over the robot
  Ellipsoid,      ///< the velocity manipulability ellipsoid at the tool point
  Ghost,          ///< a second robot drawn translucent over the first (a design)
  Task,           ///< the waypoints and their polyline
  SweptPath,      ///< a timed path's tool positions
  WorkspaceCloud, ///< a sampled workspace, coloured, with its colour bar
};
inline constexpr std::array<SceneLayer, 7> kSceneLayers = {
    SceneLayer::Robot, SceneLayer::Frames,    SceneLayer::Ellipsoid,     SceneLayer::Ghost,
    SceneLayer::Task,  SceneLayer::SweptPath, SceneLayer::WorkspaceCloud};
/// "robot", "frames", "ellipsoid", "ghost", "task", "swept-path", "workspace-cloud".
std::string_view sceneLayerName(SceneLayer layer);

class RobotScene {
public:
  RobotScene();
  ~RobotScene();
  RobotScene(const RobotScene&) = delete;
  RobotScene& operator=(const RobotScene&) = delete;

  /// Adds the scene's two renderers to `window` (two layers: the triads over the rest).
  void addTo(vtkRenderWindow* window);
  /// The renderer whose camera the user moves.
  vtkRenderer* interactiveRenderer() const;

  /// The robot at joint values q (size robot.dof(); the caller guarantees a valid robot).
  /// Returns true when the camera should be fitted: the first robot, or a different number of
  /// joints.
  bool setRobot(const Robot& robot, const Eigen::VectorXd& q);
  bool hasRobot() const;
  /// The ghost robot at q (size robot.dof(); a valid robot).
  void setGhostRobot(const Robot& robot, const Eigen::VectorXd& q);
  /// Waypoints as small spheres and the task path as a polyline; an empty task clears them.
  void setTask(const Task& task);
  /// The sampled workspace as points coloured by a quantity (at most kMaxCloudPoints: every
  /// k-th point of a larger cloud), undefined values grey, the colours over the 2nd to 98th
  /// percentile of the drawn values.
  void setWorkspaceCloud(const WorkspaceCloud& cloud, const CloudDisplay& display);
  static constexpr long kMaxCloudPoints = 300000;
  long workspacePointsShown() const;
  /// The range the colour bar spans (NaN without a cloud).
  std::array<double, 2> workspaceColourRange() const;
  /// The tool's positions along a timed path, as a line; an empty list clears it.
  void setSweptPath(const std::vector<Eigen::Vector3d>& points);

  /// Drops a layer's data (the robot layers Robot, Frames and Ellipsoid go with the robot).
  void clearLayer(SceneLayer layer);
  /// True when the layer has something to draw (visible or not).
  bool layerHasContent(SceneLayer layer) const;
  /// Shows or hides a layer, keeping its data. Every layer is visible at first but the
  /// ellipsoid.
  void setLayerVisible(SceneLayer layer, bool on);
  bool layerVisible(SceneLayer layer) const;

  /// Fits everything into a view of this width / height, looking from the front right and above.
  void fitCamera(double aspect);
  /// Keeps the clipping range around what is drawn; call just before rendering.
  void prepareRender();
  /// Where the scene's bounding box falls in the view, in normalised view coordinates
  /// (x0, y0, x1, y1; [-1, 1] is the visible area); none when nothing is drawn.
  std::optional<std::array<double, 4>> boundsInView() const;

private:
  struct Impl;
  std::unique_ptr<Impl> d;
};

} // namespace ui
} // namespace ms
