#include "model/task.hpp"

#include <sstream>

namespace ms {
namespace {
constexpr const char* kNames[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
}

const char* componentName(ComponentMask::Component c) {
  return kNames[c];
}

std::optional<ComponentMask::Component> componentFromName(const std::string& name) {
  for (int i = 0; i < 6; ++i)
    if (name == kNames[i]) return static_cast<ComponentMask::Component>(i);
  return std::nullopt;
}

std::string ComponentMask::toString() const {
  std::string s;
  for (int i = 0; i < 6; ++i)
    if (has(static_cast<Component>(i))) {
      if (!s.empty()) s += ',';
      s += kNames[i];
    }
  return s;
}

bool WorkspaceRegion::contains(const Eigen::Vector3d& p) const {
  if (shape == Shape::Sphere) return (p - centre).norm() <= radius;
  return (p.array() >= lower.array()).all() && (p.array() <= upper.array()).all();
}

std::string WorkspaceRegion::description() const {
  std::ostringstream s;
  s.precision(6);
  if (shape == Shape::Sphere) {
    s << "sphere at [" << centre.x() << ", " << centre.y() << ", " << centre.z() << "] m, radius "
      << radius << " m";
  } else {
    s << "box [" << lower.x() << ", " << lower.y() << ", " << lower.z() << "] - [" << upper.x()
      << ", " << upper.y() << ", " << upper.z() << "] m";
  }
  return s.str();
}

} // namespace ms
