#pragma once
// The analysis options the window uses for the robot's analysis and the comparison: the
// defaults of the core, with the user's choice of closed-form IK (Robot > Closed-Form IK Where
// Possible, kept in the settings).

#include "analysis/task_analysis.hpp"

#include <QSettings>

namespace ms {
namespace ui {

inline bool closedFormIkChosen() {
  return QSettings().value("analysis/closedFormIk", true).toBool();
}

inline void chooseClosedFormIk(bool on) {
  QSettings().setValue("analysis/closedFormIk", on);
}

/// Read on the UI thread, then handed to the worker (QSettings is not read there).
inline AnalysisOptions windowAnalysisOptions() {
  AnalysisOptions o;
  o.ik.closedForm = closedFormIkChosen();
  return o;
}

} // namespace ui
} // namespace ms
