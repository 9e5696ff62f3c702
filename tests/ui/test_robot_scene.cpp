// The robot scene rendered offscreen into a VTK window of its own, without a Qt widget: its
// layers draw, hide and clear as their data and visibility say. Needs an X server with GLX
// (ctest runs under xvfb-run), as VTK's offscreen X window does.

#include "io/project_file.hpp"
#include "ui/view3d/robot_scene.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <vector>

#ifndef MS_RESOURCE_DIR
#error "MS_RESOURCE_DIR must name the resources folder"
#endif

namespace ms::ui {
namespace {

constexpr int kWidth = 320, kHeight = 240;

struct Image {
  std::vector<unsigned char> rgb; ///< kWidth x kHeight x 3, bottom row first
  int at(int x, int y, int c) const { return rgb[static_cast<std::size_t>(3 * (y * kWidth + x) + c)]; }
};

class Offscreen {
public:
  explicit Offscreen(RobotScene& scene) {
    window->SetOffScreenRendering(1);
    window->SetSize(kWidth, kHeight);
    scene.addTo(window);
  }
  Image render(RobotScene& scene) {
    scene.prepareRender();
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    vtkUnsignedCharArray* data =
        vtkUnsignedCharArray::SafeDownCast(grab->GetOutput()->GetPointData()->GetScalars());
    Image out;
    out.rgb.assign(data->GetPointer(0), data->GetPointer(0) + 3 * kWidth * kHeight);
    return out;
  }

private:
  vtkNew<vtkRenderWindow> window;
};

/// Pixels that differ from their row's left edge (the background is a vertical gradient and the
/// fitted scene does not reach the edge).
int foreground(const Image& image) {
  int count = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 1; x < kWidth; ++x) {
      int d = 0;
      for (int c = 0; c < 3; ++c)
        d += std::abs(image.at(x, y, c) - image.at(0, y, c));
      count += d > 60;
    }
  return count;
}

int differing(const Image& a, const Image& b) {
  int count = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    int d = 0;
    for (std::size_t c = 0; c < 3; ++c)
      d += std::abs(a.rgb[i + c] - b.rgb[i + c]);
    count += d > 24;
  }
  return count;
}

Project plate() {
  return loadProject(std::string(MS_RESOURCE_DIR) + "/examples/thesis-plate.json");
}

TEST(RobotScene, RendersOffscreenWithoutAWidget) {
  const Project p = plate();
  const Robot& robot = p.robot("angular-3dof");
  RobotScene scene;
  Offscreen view(scene);
  EXPECT_EQ(foreground(view.render(scene)), 0) << "an empty scene draws nothing";
  EXPECT_TRUE(scene.setRobot(robot, Eigen::VectorXd::Constant(robot.dof(), 0.4)));
  EXPECT_FALSE(scene.setRobot(robot, Eigen::VectorXd::Constant(robot.dof(), 0.4))) << "no refit";
  scene.fitCamera(static_cast<double>(kWidth) / kHeight);
  const Image arm = view.render(scene);
  EXPECT_GT(foreground(arm), kWidth * kHeight / 50) << "the arm fills part of the view";
  const auto bounds = scene.boundsInView();
  ASSERT_TRUE(bounds.has_value());
  EXPECT_GE((*bounds)[0], -1.0);
  EXPECT_LE((*bounds)[2], 1.0);
}

// The task's waypoints are one prop whatever their number (an actor each took 4 minutes to
// draw 100,000 in software); beyond a few thousand they are points, still drawn.
TEST(RobotScene, ALongTaskIsOnePropAndStillDraws) {
  const Project p = plate();
  const Robot& robot = p.robot("angular-3dof");
  RobotScene scene;
  Offscreen view(scene);
  scene.setRobot(robot, Eigen::VectorXd::Constant(robot.dof(), 0.4));
  scene.fitCamera(static_cast<double>(kWidth) / kHeight);
  const Image arm = view.render(scene);
  vtkPropCollection* props = scene.interactiveRenderer()->GetViewProps();
  scene.setTask(p.task);
  const Image shortTask = view.render(scene);
  const int propsOfAShortTask = props->GetNumberOfItems();
  Task many = p.task;
  many.waypoints.clear();
  for (int i = 0; i < 20000; ++i) {
    Waypoint w = p.task.waypoints.front();
    const double t = i / 19999.0;
    w.position = (1.0 - t) * p.task.waypoints.front().position + t * p.task.waypoints.back().position;
    many.waypoints.push_back(w);
  }
  scene.setTask(many);
  const Image longTask = view.render(scene);
  EXPECT_EQ(props->GetNumberOfItems(), propsOfAShortTask);
  EXPECT_GT(differing(longTask, arm), 50) << "the long task draws";
  EXPECT_GT(differing(shortTask, arm), 50);
  scene.setLayerVisible(SceneLayer::Task, false);
  EXPECT_EQ(differing(view.render(scene), arm), 0);
}

TEST(RobotScene, HiddenLayersKeepTheirDataAndClearedOnesDrawNothing) {
  const Project p = plate();
  const Robot& robot = p.robot("angular-3dof");
  RobotScene scene;
  Offscreen view(scene);
  scene.setRobot(robot, Eigen::VectorXd::Constant(robot.dof(), 0.4));
  scene.fitCamera(static_cast<double>(kWidth) / kHeight);
  const Image arm = view.render(scene);
  EXPECT_FALSE(scene.layerVisible(SceneLayer::Ellipsoid)); // off by default
  for (SceneLayer l : kSceneLayers)
    if (l != SceneLayer::Ellipsoid) {
      EXPECT_TRUE(scene.layerVisible(l)) << sceneLayerName(l);
    }

  // Hiding the robot and its frames leaves the background; showing them brings back the image.
  scene.setLayerVisible(SceneLayer::Robot, false);
  scene.setLayerVisible(SceneLayer::Frames, false);
  EXPECT_EQ(foreground(view.render(scene)), 0);
  EXPECT_TRUE(scene.layerHasContent(SceneLayer::Robot));
  scene.setLayerVisible(SceneLayer::Robot, true);
  scene.setLayerVisible(SceneLayer::Frames, true);
  EXPECT_EQ(differing(view.render(scene), arm), 0);

  // The task and the ghost draw, hide and clear.
  scene.setTask(p.task);
  EXPECT_TRUE(scene.layerHasContent(SceneLayer::Task));
  const Image withTask = view.render(scene);
  EXPECT_GT(differing(withTask, arm), 100);
  scene.setLayerVisible(SceneLayer::Task, false);
  EXPECT_EQ(differing(view.render(scene), arm), 0);
  scene.setLayerVisible(SceneLayer::Task, true);
  EXPECT_EQ(differing(view.render(scene), withTask), 0);
  scene.clearLayer(SceneLayer::Task);
  EXPECT_FALSE(scene.layerHasContent(SceneLayer::Task));
  EXPECT_EQ(differing(view.render(scene), arm), 0);

  Robot longer = robot;
  longer.joints[1].a *= 0.6;
  scene.setGhostRobot(longer, Eigen::VectorXd::Constant(robot.dof(), -0.3));
  EXPECT_TRUE(scene.layerHasContent(SceneLayer::Ghost));
  EXPECT_GT(differing(view.render(scene), arm), 100);
  scene.clearLayer(SceneLayer::Ghost);
  EXPECT_FALSE(scene.layerHasContent(SceneLayer::Ghost));
  EXPECT_EQ(differing(view.render(scene), arm), 0);

  // Cleared, the robot draws nothing, and a new one asks for a camera fit.
  scene.clearLayer(SceneLayer::Robot);
  EXPECT_FALSE(scene.hasRobot());
  EXPECT_EQ(foreground(view.render(scene)), 0);
  EXPECT_TRUE(scene.setRobot(robot, Eigen::VectorXd::Constant(robot.dof(), 0.4)));
}

} // namespace
} // namespace ms::ui
