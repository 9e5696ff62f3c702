#pragma once
// The design drawn over the robot in the 3D view (the best design of a run, or a chosen Pareto
// point): its pose at the shown waypoint, solved in the background from the robot's own pose
// there. A request made while one is solving is solved next (latest wins); the UI thread only
// receives the result.

#include "analysis/task_analysis.hpp"
#include "model/robot.hpp"

#include <QFutureWatcher>
#include <QObject>

#include <optional>
#include <utility>

namespace ms {
namespace ui {

class DesignOverlay : public QObject {
  Q_OBJECT
public:
  explicit DesignOverlay(QObject* parent = nullptr);
  ~DesignOverlay() override;

  /// The design to draw (nullopt: none).
  void setDesign(const std::optional<Robot>& design);
  const std::optional<Robot>& design() const { return m_design; }

  /// Solves the design's pose at `waypoint`, starting from `start` (the robot's solution
  /// there, if it fits the design); with no design or `enabled` false, clears it.
  void update(bool enabled, const Waypoint* waypoint, const Eigen::VectorXd* start);

signals:
  /// The design at its solved pose.
  void poseReady(const ms::Robot& design, const Eigen::VectorXd& q);
  /// Nothing to draw.
  void cleared();

private:
  void onSolved();

  std::optional<Robot> m_design;
  QFutureWatcher<std::pair<Robot, Eigen::VectorXd>> m_ik;
  bool m_pending = false;
  bool m_enabled = true;
  std::optional<Waypoint> m_waypoint;
  std::optional<Eigen::VectorXd> m_start;
};

} // namespace ui
} // namespace ms
