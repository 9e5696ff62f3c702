<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.manipulatorstudio.ManipulatorStudio</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Manipulator Studio</name>
  <summary>Design serial robot manipulators for a task</summary>
  <summary xml:lang="es">Diseña manipuladores robóticos serie para una tarea</summary>
  <description>
    <p>
      Manipulator Studio rates and designs serial robot arms for a task. A robot is entered as a
      Denavit-Hartenberg table of revolute and prismatic joints, with the masses, centres of mass
      and inertias of its links, or imported from a URDF file; a task is a list of end-effector
      waypoints.
    </p>
    <p>
      At every waypoint the application solves the inverse kinematics, computes the Jacobian and
      the Newton-Euler dynamics, and rates the robot with six performance indices: condition
      number, kinematic and force manipulability, minimum singular value, dynamic manipulability
      and dynamic isotropy. Several robots are compared in tables with the best values marked.
    </p>
    <p>
      Design runs optimise the DH parameters and masses for the task with the EvoNorm
      evolutionary algorithm, CMA-ES or the multi-objective NSGA-II, in the background, with a 3D
      view of the arm and live plots of the indices and the convergence. Results export as
      tables (CSV, Markdown, LaTeX), URDF and symbolic models.
    </p>
  </description>
  <launchable type="desktop-id">org.manipulatorstudio.ManipulatorStudio.desktop</launchable>
  <provides>
    <binary>manipulator-studio</binary>
    <binary>manipulator-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>robot</keyword>
    <keyword>manipulator</keyword>
    <keyword>Denavit-Hartenberg</keyword>
    <keyword>URDF</keyword>
    <keyword>kinematics</keyword>
  </keywords>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="@PROJECT_VERSION@" date="2026-12-17"/>
  </releases>
</component>
