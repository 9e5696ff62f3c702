#include "ui/window/dock_registry.hpp"

#include <QDockWidget>
#include <QScrollArea>

#include <cstring>

namespace ms {
namespace ui {
namespace {

/// A dock's scroll area: as large as its content wants when there is room (the docks' first
/// layout is the one they had without it), as small as a scroll bar needs when there is not.
class DockScrollArea : public QScrollArea {
public:
  QSize sizeHint() const override {
    if (!widget()) return QScrollArea::sizeHint();
    const int frame = 2 * frameWidth();
    return widget()->sizeHint() + QSize(frame, frame);
  }
};

} // namespace

QDockWidget* DockRegistry::add(const DockSpec& spec) {
  auto* d = new QDockWidget(spec.title, m_window);
  d->setObjectName(spec.id);
  // Each dock scrolls when the window is smaller than its content wants, so that no dock sets
  // the window's minimum size (a 1280x720 screen holds the whole window).
  auto* scroll = new DockScrollArea;
  scroll->setObjectName(QString(spec.id) + "Scroll");
  scroll->setWidget(spec.content());
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  d->setWidget(scroll);
  m_window->addDockWidget(spec.area, d);
  if (spec.tabGroup && *spec.tabGroup)
    for (std::size_t i = m_docks.size(); i-- > 0;)
      if (m_groups[i] && std::strcmp(m_groups[i], spec.tabGroup) == 0) {
        m_window->tabifyDockWidget(m_docks[i], d);
        break;
      }
  m_docks.push_back(d);
  m_groups.push_back(spec.tabGroup);
  return d;
}

void DockRegistry::addAll(const std::vector<DockSpec>& specs) {
  for (const DockSpec& s : specs)
    add(s);
}

QDockWidget* DockRegistry::dock(const char* id) const {
  for (QDockWidget* d : m_docks)
    if (d->objectName() == QLatin1String(id)) return d;
  return nullptr;
}

} // namespace ui
} // namespace ms
