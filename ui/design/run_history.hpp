#pragma once
// The Optimisation dock's Runs tab: every design run of the project, one row each (algorithm,
// template, generations, best fitness, QEP, designed robot). Clicking a row asks for that run
// to be shown, ticking it to overlay its convergence; Compare and Delete act on the selection.
// What a run is and what showing, comparing and deleting do are the panel's.

#include "design/design_service.hpp"

#include <QList>
#include <QWidget>

#include <vector>

class QPushButton;
class QTableWidget;

namespace ms {
namespace ui {

class RunHistory : public QWidget {
  Q_OBJECT
public:
  explicit RunHistory(QWidget* parent = nullptr);

  /// Lists `runs`, the `overlaid` ones ticked and the `shown` one (-1: none) selected, without
  /// signalling.
  void fill(const std::vector<DesignRun>& runs, const QList<int>& overlaid, int shown);
  /// Selects run `index` without signalling.
  void select(int index);
  void clearSelection();
  /// The selected runs, in order.
  QList<int> selected() const;
  /// Compare needs a selection; Delete too, and not the run that is running (-1: none runs).
  void updateButtons(int runningRun);
  QTableWidget* table() const { return m_table; }

signals:
  /// The user selected this one run.
  void runChosen(int index);
  void selectionChanged();
  /// The ticked runs changed.
  void overlaidChanged(const QList<int>& runs);
  void compareRequested(const QList<int>& runs);
  /// Delete was pressed: the selected runs, the last first (so the others keep their indices).
  void deleteRequested(const QList<int>& runs);

private:
  QTableWidget* m_table = nullptr;
  QPushButton* m_compare = nullptr;
  QPushButton* m_delete = nullptr;
  bool m_filling = false;
};

} // namespace ui
} // namespace ms
