#pragma once
/// \file
/// The main window's docks as a table: each dock is an entry (its id, title, area, tab group and
/// the factory of its content), and the registry makes the dock, wraps its content in a scroll
/// area (so that no dock sets the window's minimum size) and tabs it with the earlier docks of
/// its group, in the order of the table. The window, the default layout and the tests find a
/// dock by its id.

#include <QMainWindow>
#include <QString>

#include <functional>
#include <vector>

class QDockWidget;

namespace ms {
namespace ui {

struct DockSpec {
  const char* id;       ///< the dock's object name ("dockRobot"), stable across versions
  QString title;        ///< translated
  Qt::DockWidgetArea area;
  const char* tabGroup; ///< docks of one group share a tab stack, in table order ("": none)
  std::function<QWidget*()> content; ///< makes the dock's content (called once, by add())
};

class DockRegistry {
public:
  explicit DockRegistry(QMainWindow* window) : m_window(window) {}

  /// Makes the dock of `spec` and returns it.
  QDockWidget* add(const DockSpec& spec);
  /// Every dock of `specs`, in order.
  void addAll(const std::vector<DockSpec>& specs);
  /// The dock with this id (null when there is none).
  QDockWidget* dock(const char* id) const;
  const std::vector<QDockWidget*>& docks() const { return m_docks; }

private:
  QMainWindow* m_window;
  std::vector<QDockWidget*> m_docks;
  std::vector<const char*> m_groups; ///< each dock's tab group, parallel to m_docks
};

} // namespace ui
} // namespace ms
