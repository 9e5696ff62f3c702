#pragma once
// The open project: the core project, its file, its undo stack, and the robot being edited.
// Every change goes through an undoable command; views and models listen to the signals.

#include "io/project_file.hpp"

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QUndoStack>

#include <optional>
#include <string>

namespace ms {
namespace ui {

class ProjectDocument : public QObject {
  Q_OBJECT
public:
  explicit ProjectDocument(QObject* parent = nullptr);

  const Project& project() const { return m_project; }
  QUndoStack* undoStack() { return &m_undo; }

  /// The robot the editors and the 3D view show; -1 when the project has none.
  int currentRobot() const { return m_current; }
  const Robot* robot() const;
  void setCurrentRobot(int index);

  QString filePath() const { return m_path; }
  bool isModified() const { return !m_undo.isClean(); }

  /// Replaces everything (New, Open); clears the undo history.
  void reset(Project project, const QString& path);
  /// Loads a file; throws ms::ProjectError.
  void load(const QString& path);
  /// Like reset(), for recovered work: tied to `path` but marked modified (it is not saved).
  void resetRecovered(Project project, const QString& path);
  /// True when the file was written by someone else since this document read or saved it.
  bool changedOnDisk() const;
  /// Saves atomically; on success the document is clean. Throws ms::ProjectError.
  void save(const QString& path);

  // Undoable edits. The new value must be valid (callers validate first).
  void editRobot(int index, const Robot& after, const QString& text);
  void editTask(const Task& after, const QString& text);
  void addRobot(const Robot& robot, const QString& text);
  void removeRobot(int index, const QString& text);
  /// The project's design runs, oldest first (its "designs" section).
  const std::vector<DesignRun>& designs() const { return m_project.designs; }
  /// Replaces run `index`, or appends `run` when `index` is not a run's (e.g. -1), undoably.
  void setDesign(int index, const DesignRun& run, const QString& text);
  /// Removes run `index`, undoably (nothing when there is no such run).
  void removeDesign(int index, const QString& text);
  /// Adds a robot and sets run `index` (as setDesign) in one undo step.
  void addRobotAndDesign(const Robot& robot, int index, const DesignRun& run, const QString& text);

  // Used by the undo commands only.
  void setRobotDirect(int index, const Robot& robot);
  void setTaskDirect(const Task& task);
  void setRobotsDirect(const std::vector<Robot>& robots, int current);
  void setDesignsDirect(const std::vector<DesignRun>& runs);

signals:
  void robotChanged(int index); ///< one robot's parameters changed
  void robotsChanged();         ///< robots added, removed or renamed; current may have moved
  void taskChanged();
  void designChanged(); ///< a design run was added, changed or removed
  void currentRobotChanged(int index);
  void projectReset();
  void filePathChanged(const QString& path);
  void modifiedChanged(bool modified);

private:
  Project m_project;
  QString m_path;
  QDateTime m_diskTime; // of the file when it was read or saved here
  qint64 m_diskSize = -1;
  void rememberDiskState();
  int m_current = -1;
  QUndoStack m_undo;
};

} // namespace ui
} // namespace ms
