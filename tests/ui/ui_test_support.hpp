#pragma once
// Helpers shared by the desktop application's tests.

#include "ui/trajectory/trajectory_panel.hpp"

#include <QApplication>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QPushButton>
#include <QString>
#include <QTimer>
#include <QWidget>

#include <functional>

namespace ms::ui::test {

/// Before each test: the window reopens a project on the robot it showed last (a setting), so a
/// test that switched robots in a bundled project would decide which robot the next test sees.
inline void forgetShownRobots() {
  QSettings().remove("currentRobots");
}

/// Waits for the Trajectory dock's next plan and for the plans queued after it.
inline bool waitForPlan(TrajectoryPanel* panel, QSignalSpy& planned, int timeoutMs = 30000) {
  if (!planned.wait(timeoutMs)) return false;
  while (panel->planning() || planned.wait(300)) {
  }
  return panel->result() != nullptr;
}

inline QString resource(const char* relative) {
  return QStringLiteral(MS_RESOURCE_DIR "/") + relative;
}

/// Clicks `button` of the next modal message box whenever it shows (keeping its text in `text`
/// when given).
/// The child widget of `parent` called `name`; aborts the test program when there is none.
template <typename T> T* child(QWidget* parent, const char* name) {
  T* w = parent->findChild<T*>(name);
  if (!w) qFatal("no child %s", name);
  return w;
}

inline void answerNextMessageBox(QMessageBox::StandardButton button, QString* text = nullptr) {
  auto* timer = new QTimer(qApp);
  QObject::connect(timer, &QTimer::timeout, timer, [timer, button, text] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      timer->stop();
      timer->deleteLater();
      if (text) *text = box->text();
      if (QAbstractButton* b = box->button(button))
        b->click();
      else
        box->accept();
    }
  });
  timer->start(20);
}

/// Runs `act` on the next modal dialog of type D once it is shown (act accepts or rejects it).
template <class D>
void onNextDialog(std::function<void(D*)> act) {
  auto* timer = new QTimer(qApp);
  QObject::connect(timer, &QTimer::timeout, timer, [timer, act = std::move(act)] {
    if (auto* d = qobject_cast<D*>(QApplication::activeModalWidget())) {
      timer->stop();
      timer->deleteLater();
      act(d);
    }
  });
  timer->start(20);
}

} // namespace ms::ui::test
