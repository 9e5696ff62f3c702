#include "ui/design/design_overlay.hpp"

#include "ik/ik_solver.hpp"

#include <QtConcurrent/QtConcurrentRun>

namespace ms {
namespace ui {

DesignOverlay::DesignOverlay(QObject* parent) : QObject(parent) {
  connect(&m_ik, &QFutureWatcherBase::finished, this, &DesignOverlay::onSolved);
}

DesignOverlay::~DesignOverlay() {
  m_ik.waitForFinished();
}

void DesignOverlay::setDesign(const std::optional<Robot>& design) {
  m_design = design;
}

void DesignOverlay::update(bool enabled, const Waypoint* waypoint, const Eigen::VectorXd* start) {
  m_enabled = enabled;
  if (!enabled || !m_design || !waypoint) {
    m_pending = false;
    emit cleared();
    return;
  }
  m_waypoint = *waypoint;
  if (start && start->size() == m_design->dof())
    m_start = *start;
  else
    m_start.reset();
  if (m_ik.isRunning()) { // the latest request is solved when this one ends
    m_pending = true;
    return;
  }
  m_pending = false;
  std::vector<JointVector> starts;
  if (m_start) starts.push_back(*m_start);
  const Robot design = *m_design;
  const Waypoint target = *m_waypoint;
  m_ik.setFuture(QtConcurrent::run([design, target, starts] {
    IkOptions o;
    o.restarts = 8;
    IkSolver solver(o);
    const IkResult& ik = solver.solve(design, target, starts);
    return std::make_pair(design, Eigen::VectorXd(ik.best.q));
  }));
}

void DesignOverlay::onSolved() {
  if (m_pending) {
    const Eigen::VectorXd start = m_start.value_or(Eigen::VectorXd());
    update(m_enabled, m_waypoint ? &*m_waypoint : nullptr, m_start ? &start : nullptr);
    return;
  }
  const auto [design, q] = m_ik.result();
  if (!m_enabled || !m_design || q.size() != design.dof()) {
    emit cleared();
    return;
  }
  emit poseReady(design, q);
}

} // namespace ui
} // namespace ms
