#pragma once
// Display units of the editors: degrees or radians, millimetres or metres. Files and core stay SI.

#include <QCoreApplication>
#include <QLocale>
#include <QString>

#include <cmath>

namespace ms {
namespace ui {

struct Units {
  bool degrees = true;
  bool millimetres = false;

  double angleFactor() const { return degrees ? 180.0 / 3.14159265358979323846 : 1.0; }
  double lengthFactor() const { return millimetres ? 1000.0 : 1.0; }
  QString angleUnit() const { return degrees ? QStringLiteral("deg") : QStringLiteral("rad"); }
  QString lengthUnit() const { return millimetres ? QStringLiteral("mm") : QStringLiteral("m"); }

  /// Loads and stores the choice in QSettings ("units/degrees", "units/millimetres").
  static Units load();
  void save() const;
};

/// A number for people, the one rule of every view and editor: the user's locale, `digits`
/// significant digits, "∞" / "-∞" for infinities and "undefined" for NaN. (Files and the command
/// line use core's formatNumber(), in the C locale.)
inline QString displayNumber(double v, int digits = 6) {
  if (std::isnan(v)) return QCoreApplication::translate("Number", "undefined");
  if (std::isinf(v)) return v > 0 ? QStringLiteral("∞") : QStringLiteral("-∞");
  return QLocale().toString(v, 'g', digits);
}

/// Digits of the editable cells (enough to edit a value without rounding it away).
inline constexpr int kEditDigits = 10;

} // namespace ui
} // namespace ms
