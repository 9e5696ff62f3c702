// manipulator-cli's model verbs: fk, jacobian, dynamics, indices (at one configuration).

#include "cli_common.hpp"
#include "cli_output.hpp"

#include "dynamics/dynamics.hpp"
#include "indices/indices.hpp"
#include "kinematics/jacobian.hpp"
#include "model/validation.hpp"

#include <cmath>
#include <iostream>

namespace ms::cli {
namespace {

using nlohmann::json;

std::string jointRow(const Robot& r, const Eigen::VectorXd& v, bool degrees) {
  std::string s;
  for (int i = 0; i < r.dof(); ++i) {
    const double f = degrees && r.joints[i].isRevolute() ? 1.0 / kDeg : 1.0;
    s += (i ? ", " : "") + text(v(i) * f);
  }
  return s;
}

json poseJson(const Eigen::Isometry3d& X) {
  return json{{"position", vectorJson(X.translation())},
              {"rotation", matrixJson(X.linear())},
              {"rpy", vectorJson(rpyFromRotation(X.linear()))}};
}


int runFk(const Options& o) {
  const Loaded l = load(o);
  const Robot& r = *l.robot;
  const Eigen::VectorXd q = jointValues(r, o.q, "--q", o.degrees);
  KinematicsData kin;
  forwardKinematics(r, q, kin);
  if (o.asJson) {
    json out = header(r, "fk");
    out["q"] = vectorJson(q);
    json frames = json::array();
    for (int i = 0; i <= r.dof(); ++i)
      frames.push_back(poseJson(kin.frames[i]));
    out["frames"] = std::move(frames);
    out["tool"] = poseJson(kin.tool);
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  const double af = o.degrees ? 1.0 / kDeg : 1.0;
  const char* au = o.degrees ? "deg" : "rad";
  std::cout << describe(r) << "\nq = (" << jointRow(r, q, o.degrees) << ")\n\n";
  Table t({"frame", "x [m]", "y [m]", "z [m]", std::string("roll [") + au + "]",
           std::string("pitch [") + au + "]", std::string("yaw [") + au + "]"});
  auto row = [&](const std::string& name, const Eigen::Isometry3d& X) {
    const Eigen::Vector3d p = X.translation(), rpy = rpyFromRotation(X.linear());
    t.add({name, text(p.x()), text(p.y()), text(p.z()), text(rpy.x() * af), text(rpy.y() * af),
           text(rpy.z() * af)});
  };
  for (int i = 0; i <= r.dof(); ++i)
    row(i == 0 ? "0 (base)" : std::to_string(i), kin.frames[i]);
  row("tool", kin.tool);
  std::cout << t.str();
  return 0;
}

int runJacobian(const Options& o) {
  const Loaded l = load(o);
  const Robot& r = *l.robot;
  const Eigen::VectorXd q = jointValues(r, o.q, "--q", o.degrees);
  KinematicsData kin;
  Jacobian J, Ja;
  geometricJacobian(r, q, kin, J);
  const Eigen::Vector3d rpy = rpyFromRotation(kin.tool.linear());
  std::string analyticError;
  try {
    analyticJacobianRpy(J, rpy, Ja);
  } catch (const std::domain_error& e) {
    analyticError = e.what();
  }
  if (o.asJson) {
    json out = header(r, "jacobian");
    out["q"] = vectorJson(q);
    out["rows"] = {"vx", "vy", "vz", "wx", "wy", "wz"};
    out["geometric"] = matrixJson(J);
    if (analyticError.empty())
      out["analytic_rpy"] = matrixJson(Ja);
    else
      out["analytic_rpy"] = nullptr, out["analytic_rpy_error"] = analyticError;
    out["tool_rpy"] = vectorJson(rpy);
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << describe(r) << "\nq = (" << jointRow(r, q, o.degrees) << ")\n\n"
            << "Geometric Jacobian of the tool point, rows [vx vy vz wx wy wz] in the world frame\n"
            << "(columns per joint; m/rad or 1 for revolute, 1 or 0 for prismatic):\n"
            << matrixText(J)
            << "\nAnalytic Jacobian, rows [x y z roll pitch yaw] (thesis Eq. 2.2.4):\n"
            << (analyticError.empty() ? matrixText(Ja) : "  " + analyticError + "\n");
  return 0;
}

int runDynamics(const Options& o) {
  const Loaded l = load(o);
  const Robot& r = *l.robot;
  const Eigen::VectorXd q = jointValues(r, o.q, "--q", o.degrees);
  const Eigen::VectorXd qd = jointValues(r, o.qd, "--qd", o.degrees);
  const Eigen::VectorXd qdd = jointValues(r, o.qdd, "--qdd", o.degrees);
  Vector6d wrench = Vector6d::Zero();
  if (!o.wrench.empty()) {
    const std::vector<double> w = parseList(o.wrench, "--wrench");
    if (w.size() != 6)
      throw std::invalid_argument("--wrench needs 6 values fx,fy,fz,nx,ny,nz; got " +
                                  std::to_string(w.size()));
    for (int i = 0; i < 6; ++i)
      wrench(i) = w[i];
  }
  DynamicsData dyn;
  const Eigen::VectorXd tau = rnea(r, dyn, q, qd, qdd, o.wrench.empty() ? nullptr : &wrench);
  const Eigen::MatrixXd M = massMatrix(r, dyn, q);
  const Eigen::MatrixXd C = coriolisMatrix(r, dyn, q, qd);
  const Eigen::VectorXd G = gravityTorques(r, dyn, q);
  const Eigen::VectorXd Cqd = C * qd;
  if (o.asJson) {
    json out = header(r, "dynamics");
    out["q"] = vectorJson(q);
    out["qd"] = vectorJson(qd);
    out["qdd"] = vectorJson(qdd);
    out["tip_wrench"] = vectorJson(wrench);
    out["gravity"] = vectorJson(r.gravity);
    out["tau"] = vectorJson(tau);
    out["mass_matrix"] = matrixJson(M);
    out["coriolis_matrix"] = matrixJson(C);
    out["coriolis_torques"] = vectorJson(Cqd);
    out["gravity_torques"] = vectorJson(G);
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << describe(r) << "\nq   = (" << jointRow(r, q, o.degrees) << ")\nqd  = ("
            << jointRow(r, qd, o.degrees) << ")" << (o.degrees ? " per s" : "") << "\nqdd = ("
            << jointRow(r, qdd, o.degrees) << ")" << (o.degrees ? " per s^2" : "") << "\n";
  if (!o.wrench.empty())
    std::cout << "tool exerts on its environment: f = (" << text(wrench(0)) << ", "
              << text(wrench(1)) << ", " << text(wrench(2)) << ") N, n = (" << text(wrench(3))
              << ", " << text(wrench(4)) << ", " << text(wrench(5)) << ") N m\n";
  std::cout << "\ntau = M(q) qdd + C(q, qd) qd + G(q)" << (o.wrench.empty() ? "" : " + J^T w")
            << " [N m or N]\n";
  Table t({"joint", "tau", "C qd", "G"});
  for (int i = 0; i < r.dof(); ++i)
    t.add({r.joints[i].name, text(tau(i)), text(Cqd(i)), text(G(i))});
  std::cout << t.str() << "\nM(q) [kg m^2, kg m, kg]:\n"
            << matrixText(M) << "\nC(q, qd):\n"
            << matrixText(C);
  return 0;
}

int runIndices(const Options& o) {
  const Loaded l = load(o);
  const Robot& r = *l.robot;
  const Eigen::VectorXd q = jointValues(r, o.q, "--q", o.degrees);
  ComponentMask rows = ComponentMask::position();
  std::string rowsSource = "default";
  if (!o.rows.empty()) {
    rows = parseRows(o.rows);
    rowsSource = "--rows";
  } else if (!l.project.task.waypoints.empty()) {
    rows = l.project.task.waypoints.front().constrained;
    rowsSource = "task";
  }
  IndexData data;
  double L = 1.0;
  std::string lengthSource = "unused";
  if (needsCharacteristicLength(rows)) {
    if (o.length == "auto") {
      const std::vector<Eigen::VectorXd> qs{q};
      L = optimalCharacteristicLength(r, data, qs, rows);
      lengthSource = "auto";
    } else {
      const std::vector<double> v = parseList(o.length, "--length");
      if (v.size() != 1 || !(v[0] > 0.0))
        throw std::invalid_argument("--length must be a positive length in metres or 'auto'");
      L = v[0];
      lengthSource = "user";
    }
  }
  const IndexValues v = evaluateIndices(r, data, q, {rows, L});
  std::vector<std::string> notes;
  if (v.flags.jacobianSingular)
    notes.push_back("the task Jacobian is singular here: CN = inf, KM = MSV = 0, FM = inf");
  if (v.flags.massless)
    notes.push_back("the robot has no mass: DI is undefined");
  else if (v.flags.massMatrixSingular)
    notes.push_back("M(q) is singular (a joint moves no inertia, e.g. a point mass on its axis): "
                    "DM is undefined");

  if (o.asJson) {
    json out = header(r, "indices");
    out["q"] = vectorJson(q);
    out["rows"] = rows.toString();
    out["rows_source"] = rowsSource;
    out["characteristic_length"] = v.characteristicLength;
    out["characteristic_length_source"] = lengthSource;
    json indices = json::object(), better = json::object();
    for (Index i : kAllIndices) {
      indices[std::string(indexName(i))] = number(v.value(i));
      better[std::string(indexName(i))] = std::string(betterName(indexDirection(i)));
    }
    out["indices"] = std::move(indices);
    out["better"] = std::move(better);
    out["singular_values"] = vectorJson(data.sigma);
    out["flags"] = {{"jacobian_singular", v.flags.jacobianSingular},
                    {"mass_matrix_singular", v.flags.massMatrixSingular},
                    {"massless", v.flags.massless}};
    out["notes"] = notes;
    std::cout << out.dump(2) << '\n';
    return 0;
  }
  std::cout << describe(r) << "\nq = (" << jointRow(r, q, o.degrees)
            << ")\ntask rows: " << rows.toString() << " (" << v.rows << " x " << r.dof()
            << " Jacobian, from " << rowsSource << ")\ncharacteristic length L: "
            << (lengthSource == "unused"
                    ? std::string("not needed (rows do not mix translation and rotation)")
                    : text(v.characteristicLength) + " m (" + lengthSource + ")")
            << "\n\n";
  Table t({"index", "value", "better", "meaning"}, "lrll");
  for (Index i : kAllIndices)
    t.add({std::string(indexName(i)), text(v.value(i)),
           std::string(betterName(indexDirection(i))), std::string(indexLongName(i))});
  std::cout << t.str();
  for (const std::string& n : notes)
    std::cout << "note: " << n << '\n';
  return 0;
}


} // namespace

void addModelCommands(CLI::App& app, Options& o) {
  CLI::App* fk = app.add_subcommand("fk", "forward kinematics: every DH frame and the tool");
  addCommonOptions(fk, o);
  CLI::App* jac =
      app.add_subcommand("jacobian", "geometric and analytic (roll-pitch-yaw) Jacobians");
  addCommonOptions(jac, o);
  CLI::App* dyn = app.add_subcommand("dynamics", "Newton-Euler torques, M(q), C(q, qd), G(q)");
  addCommonOptions(dyn, o);
  dyn->add_option("--qd", o.qd, "joint velocities (rad/s or m/s; deg/s with --deg); default 0");
  dyn->add_option("--qdd", o.qdd, "joint accelerations; default 0");
  dyn->add_option("--wrench", o.wrench,
                  "fx,fy,fz,nx,ny,nz: wrench the tool exerts on its environment, world frame, "
                  "moment about the tool point");
  CLI::App* ind = app.add_subcommand("indices", "the six performance indices at one configuration");
  addCommonOptions(ind, o);
  ind->add_option("--rows", o.rows,
                  "task rows: position, pose, or a list of x,y,z,roll,pitch,yaw (default: the "
                  "task's first waypoint, else position)");
  ind->add_option("--length", o.length, "characteristic length L in metres, or auto (default)");
  fk->callback(verb([&o] { return runFk(o); }));
  jac->callback(verb([&o] { return runJacobian(o); }));
  dyn->callback(verb([&o] { return runDynamics(o); }));
  ind->callback(verb([&o] { return runIndices(o); }));
}

} // namespace ms::cli
