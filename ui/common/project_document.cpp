#include "ui/common/project_document.hpp"
#include "design/design_fields.hpp"

#include <QFileInfo>

#include <QUndoCommand>

namespace ms {
namespace ui {
namespace {

class RobotCommand : public QUndoCommand {
public:
  RobotCommand(ProjectDocument* doc, int index, Robot before, Robot after, const QString& text)
      : QUndoCommand(text), m_doc(doc), m_index(index), m_before(std::move(before)),
        m_after(std::move(after)) {}
  void undo() override { m_doc->setRobotDirect(m_index, m_before); }
  void redo() override { m_doc->setRobotDirect(m_index, m_after); }

private:
  ProjectDocument* m_doc;
  int m_index;
  Robot m_before, m_after;
};

class TaskCommand : public QUndoCommand {
public:
  TaskCommand(ProjectDocument* doc, Task before, Task after, const QString& text)
      : QUndoCommand(text), m_doc(doc), m_before(std::move(before)), m_after(std::move(after)) {}
  void undo() override { m_doc->setTaskDirect(m_before); }
  void redo() override { m_doc->setTaskDirect(m_after); }

private:
  ProjectDocument* m_doc;
  Task m_before, m_after;
};

class RobotListCommand : public QUndoCommand {
public:
  RobotListCommand(ProjectDocument* doc, std::vector<Robot> before, int currentBefore,
                   std::vector<Robot> after, int currentAfter, const QString& text)
      : QUndoCommand(text), m_doc(doc), m_before(std::move(before)), m_after(std::move(after)),
        m_currentBefore(currentBefore), m_currentAfter(currentAfter) {}
  void undo() override { m_doc->setRobotsDirect(m_before, m_currentBefore); }
  void redo() override { m_doc->setRobotsDirect(m_after, m_currentAfter); }

private:
  ProjectDocument* m_doc;
  std::vector<Robot> m_before, m_after;
  int m_currentBefore, m_currentAfter;
};

class DesignsCommand : public QUndoCommand {
public:
  DesignsCommand(ProjectDocument* doc, std::vector<DesignRun> before, std::vector<DesignRun> after,
                 const QString& text)
      : QUndoCommand(text), m_doc(doc), m_before(std::move(before)), m_after(std::move(after)) {}
  void undo() override { m_doc->setDesignsDirect(m_before); }
  void redo() override { m_doc->setDesignsDirect(m_after); }

private:
  ProjectDocument* m_doc;
  std::vector<DesignRun> m_before, m_after;
};

} // namespace

ProjectDocument::ProjectDocument(QObject* parent) : QObject(parent) {
  connect(&m_undo, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

const Robot* ProjectDocument::robot() const {
  return m_current >= 0 && m_current < static_cast<int>(m_project.robots.size())
             ? &m_project.robots[m_current]
             : nullptr;
}

void ProjectDocument::setCurrentRobot(int index) {
  if (index < -1 || index >= static_cast<int>(m_project.robots.size()) || index == m_current)
    return;
  m_current = index;
  emit currentRobotChanged(index);
}

void ProjectDocument::reset(Project project, const QString& path) {
  m_project = std::move(project);
  m_current = m_project.robots.empty() ? -1 : 0;
  m_undo.clear();
  m_undo.setClean();
  if (m_path != path) {
    m_path = path;
    emit filePathChanged(path);
  }
  emit projectReset();
  emit currentRobotChanged(m_current);
  emit modifiedChanged(false);
}

void ProjectDocument::load(const QString& path) {
  Project p = loadProject(path.toStdString());
  reset(std::move(p), path);
  rememberDiskState();
}

void ProjectDocument::resetRecovered(Project project, const QString& path) {
  reset(std::move(project), path);
  rememberDiskState(); // the file as it is now: the recovered changes are on top of it
  m_undo.resetClean(); // not saved: Save, the prompt on closing and autosave all apply
  emit modifiedChanged(true);
}

void ProjectDocument::save(const QString& path) {
  saveProject(m_project, path.toStdString());
  m_undo.setClean();
  if (m_path != path) {
    m_path = path;
    emit filePathChanged(path);
  }
  rememberDiskState();
}

void ProjectDocument::rememberDiskState() {
  const QFileInfo info(m_path);
  m_diskTime = info.exists() ? info.lastModified() : QDateTime();
  m_diskSize = info.exists() ? info.size() : -1;
}

bool ProjectDocument::changedOnDisk() const {
  if (m_path.isEmpty()) return false;
  const QFileInfo info(m_path);
  if (!info.exists()) return m_diskSize >= 0; // removed meanwhile
  return info.lastModified() != m_diskTime || info.size() != m_diskSize;
}

void ProjectDocument::editRobot(int index, const Robot& after, const QString& text) {
  m_undo.push(new RobotCommand(this, index, m_project.robots.at(index), after, text));
}

void ProjectDocument::editTask(const Task& after, const QString& text) {
  m_undo.push(new TaskCommand(this, m_project.task, after, text));
}

void ProjectDocument::addRobot(const Robot& robot, const QString& text) {
  std::vector<Robot> after = m_project.robots;
  after.push_back(robot);
  m_undo.push(new RobotListCommand(this, m_project.robots, m_current, std::move(after),
                                   static_cast<int>(m_project.robots.size()), text));
}

void ProjectDocument::removeRobot(int index, const QString& text) {
  std::vector<Robot> after = m_project.robots;
  after.erase(after.begin() + index);
  const int current = after.empty() ? -1 : std::min(index, static_cast<int>(after.size()) - 1);
  m_undo.push(
      new RobotListCommand(this, m_project.robots, m_current, std::move(after), current, text));
}

void ProjectDocument::setDesign(int index, const DesignRun& run, const QString& text) {
  std::vector<DesignRun> after = m_project.designs;
  const bool replaces = index >= 0 && index < static_cast<int>(after.size());
  DesignRun r = run; // its id unique in the project (a run of the same settings as another)
  r.id = uniqueRunId(run.id, after, replaces ? &after[static_cast<std::size_t>(index)] : nullptr);
  if (replaces)
    after[static_cast<std::size_t>(index)] = std::move(r);
  else
    after.push_back(std::move(r));
  m_undo.push(new DesignsCommand(this, m_project.designs, std::move(after), text));
}

void ProjectDocument::removeDesign(int index, const QString& text) {
  if (index < 0 || index >= static_cast<int>(m_project.designs.size())) return;
  std::vector<DesignRun> after = m_project.designs;
  after.erase(after.begin() + index);
  m_undo.push(new DesignsCommand(this, m_project.designs, std::move(after), text));
}

void ProjectDocument::addRobotAndDesign(const Robot& robot, int index, const DesignRun& run,
                                        const QString& text) {
  m_undo.beginMacro(text);
  addRobot(robot, text);
  setDesign(index, run, text);
  m_undo.endMacro();
}

void ProjectDocument::setDesignsDirect(const std::vector<DesignRun>& runs) {
  m_project.designs = runs;
  emit designChanged();
}

void ProjectDocument::setRobotDirect(int index, const Robot& robot) {
  m_project.robots.at(index) = robot;
  emit robotChanged(index);
}

void ProjectDocument::setTaskDirect(const Task& task) {
  m_project.task = task;
  emit taskChanged();
}

void ProjectDocument::setRobotsDirect(const std::vector<Robot>& robots, int current) {
  m_project.robots = robots;
  m_current = current;
  emit robotsChanged();
  emit currentRobotChanged(current);
}

} // namespace ui
} // namespace ms
