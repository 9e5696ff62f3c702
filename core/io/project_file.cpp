#include "io/project_file.hpp"
#include "trajectory/trajectory.hpp"

#include "io/atomic_file.hpp"
#include "io/design_json_detail.hpp"
#include "io/drive_json_detail.hpp"
#include "io/json_reader.hpp"
#include "io/read_file.hpp"

#include "model/validation.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <set>

namespace ms {
namespace {

using json = nlohmann::json;
using io::Node;

/// The transform of an object's "xyz" and "rpy" keys (each zero when absent).
Eigen::Isometry3d xyzRpy(const Node& node) {
  const Eigen::Vector3d xyz = node.has("xyz") ? node.key("xyz").vector3() : Eigen::Vector3d::Zero();
  const Eigen::Vector3d rpy = node.has("rpy") ? node.key("rpy").vector3() : Eigen::Vector3d::Zero();
  return transformFromXyzRpy(xyz, rpy);
}

Eigen::Isometry3d readTransform(const Node& node) {
  node.requireObject({"xyz", "rpy"});
  return xyzRpy(node);
}

const char* shapeKindName(Shape::Kind k) {
  switch (k) {
  case Shape::Kind::Mesh: return "mesh";
  case Shape::Kind::Box: return "box";
  case Shape::Kind::Cylinder: return "cylinder";
  case Shape::Kind::Sphere: return "sphere";
  }
  return "mesh";
}

Shape readShape(const Node& node) {
  node.requireObject({"type", "collision", "xyz", "rpy", "mesh", "scale", "size", "radius",
                      "length", "material", "rgba"});
  Shape s;
  const std::string type = node.stringOr("type", "mesh");
  bool known = false;
  for (Shape::Kind k : {Shape::Kind::Mesh, Shape::Kind::Box, Shape::Kind::Cylinder,
                        Shape::Kind::Sphere})
    if (type == shapeKindName(k)) {
      s.kind = k;
      known = true;
    }
  if (!known)
    node.key("type").fail("must be \"mesh\", \"box\", \"cylinder\" or \"sphere\", not \"" +
                          type + "\"");
  if (node.has("collision")) s.collision = node.key("collision").boolean();
  s.origin = xyzRpy(node);
  s.mesh = node.stringOr("mesh", "");
  if (node.has("scale")) s.size = node.key("scale").vector3();
  if (node.has("size")) s.size = node.key("size").vector3();
  s.radius = node.numberOr("radius", 0.0);
  s.length = node.numberOr("length", 0.0);
  s.material = node.stringOr("material", "");
  if (node.has("rgba")) {
    const Node rgba = node.key("rgba");
    if (rgba.arraySize() != 4) rgba.fail("expected [r, g, b, a]");
    for (std::size_t k = 0; k < 4; ++k)
      s.color[k] = rgba.at(k).number();
    s.hasColor = true;
  }
  return s;
}

std::vector<Shape> readShapes(const Node& node) {
  std::vector<Shape> out;
  for (std::size_t i = 0, n = node.arraySize(); i < n; ++i)
    out.push_back(readShape(node.at(i)));
  return out;
}

Joint readJoint(const Node& node, std::size_t index) {
  node.requireObject({"name", "type", "theta", "d", "a", "alpha", "sign", "offset", "limits",
                      "velocity_limit", "effort_limit", "damping", "friction", "drive"});
  Joint j;
  j.name = node.stringOr("name", "q" + std::to_string(index + 1));
  const std::string type = node.stringOr("type", "revolute");
  if (type == "revolute")
    j.type = JointType::Revolute;
  else if (type == "prismatic")
    j.type = JointType::Prismatic;
  else
    node.key("type").fail("must be \"revolute\" or \"prismatic\", not \"" + type + "\"");
  if (j.isRevolute() && node.has("theta"))
    node.key("theta").fail("a revolute joint's theta is its variable; give the constant angle as "
                           "\"offset\"");
  if (!j.isRevolute() && node.has("d"))
    node.key("d").fail("a prismatic joint's d is its variable; give the constant length as "
                       "\"offset\"");
  j.theta = node.numberOr("theta", 0.0);
  j.d = node.numberOr("d", 0.0);
  j.a = node.numberOr("a", 0.0);
  j.alpha = node.numberOr("alpha", 0.0);
  j.sign = node.numberOr("sign", 1.0);
  j.offset = node.numberOr("offset", 0.0);
  if (node.has("limits")) {
    const Node limits = node.key("limits");
    if (limits.arraySize() != 2) limits.fail("expected [lower, upper]");
    j.lower = limits.at(0).numberOrNull(-std::numeric_limits<double>::infinity());
    j.upper = limits.at(1).numberOrNull(std::numeric_limits<double>::infinity());
  }
  j.velocityLimit = node.numberOr("velocity_limit", j.velocityLimit);
  j.effortLimit = node.numberOr("effort_limit", j.effortLimit);
  j.damping = node.numberOr("damping", 0.0);
  j.friction = node.numberOr("friction", 0.0);
  return j;
}

/// {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"}, each 0 when absent.
Eigen::Matrix3d readInertia(const Node& in) {
  in.requireObject({"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
  const double ixx = in.numberOr("ixx", 0), iyy = in.numberOr("iyy", 0), izz = in.numberOr("izz", 0);
  const double ixy = in.numberOr("ixy", 0), ixz = in.numberOr("ixz", 0), iyz = in.numberOr("iyz", 0);
  Eigen::Matrix3d I;
  I << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  return I;
}

Link readLink(const Node& node) {
  node.requireObject({"name", "mass", "com", "inertia", "shapes"});
  Link l;
  l.name = node.stringOr("name", "");
  if (node.has("shapes")) l.shapes = readShapes(node.key("shapes"));
  l.mass = node.numberOr("mass", 0.0);
  if (node.has("com")) l.com = node.key("com").vector3();
  if (node.has("inertia")) l.inertia = readInertia(node.key("inertia"));
  return l;
}

/// {"segments": [{"type": "ptp"|"lin"|"circ", "speed", "acceleration", "duration", "law",
/// "via"}], "payload": {"mass", "com", "inertia"}, "start": [q...]}. "law" names a time law of
/// trajectory/time_law.hpp ("trapezoid" by default); "quintic": true is its earlier spelling of
/// "law": "quintic".
TaskPath readPath(const Node& node) {
  node.requireObject({"segments", "payload", "start"});
  TaskPath path;
  if (node.has("segments")) {
    const Node list = node.key("segments");
    for (std::size_t i = 0, n = list.arraySize(); i < n; ++i) {
      const Node s = list.at(i);
      s.requireObject(
          {"type", "speed", "acceleration", "duration", "law", "quintic", "via", "blend"});
      PathSegment seg;
      const std::string type = s.stringOr("type", "lin");
      const auto kind = segmentKindFromName(type);
      if (!kind) s.key("type").fail("must be \"ptp\", \"lin\" or \"circ\", not \"" + type + "\"");
      seg.kind = *kind;
      seg.law.speed = s.numberOr("speed", seg.law.speed);
      seg.law.acceleration = s.numberOr("acceleration", seg.law.acceleration);
      seg.law.duration = s.numberOr("duration", 0.0);
      if (s.has("law")) {
        const Node l = s.key("law");
        const std::string name = l.string();
        const auto law = timeLawFromName(name);
        if (!law) {
          std::string names;
          for (const TimeLawInfo* t : timeLaws())
            names += (names.empty() ? "\"" : ", \"") + std::string(t->name) + "\"";
          l.fail("must be " + names + ", not \"" + name + "\"");
        }
        seg.law.kind = *law;
      }
      if (s.has("quintic")) {
        const bool quintic = s.key("quintic").boolean();
        if (s.has("law") && quintic != (seg.law.kind == TimeLawKind::Quintic))
          s.key("quintic").fail("contradicts \"law\" (write only \"law\")");
        if (quintic) seg.law.kind = TimeLawKind::Quintic;
      }
      seg.blend = s.numberOr("blend", 0.0);
      if (seg.kind == SegmentKind::Circ) {
        if (!s.has("via")) s.fail("a \"circ\" segment needs its \"via\" point");
        seg.via = s.key("via").vector3();
      } else if (s.has("via")) {
        s.key("via").fail("only a \"circ\" segment has a via point");
      }
      path.segments.push_back(seg);
    }
  }
  if (node.has("payload")) {
    const Node p = node.key("payload");
    p.requireObject({"mass", "com", "inertia"});
    path.payload.mass = p.numberOr("mass", 0.0);
    if (p.has("com")) path.payload.com = p.key("com").vector3();
    if (p.has("inertia")) path.payload.inertia = readInertia(p.key("inertia"));
  }
  if (node.has("start")) {
    const Node q = node.key("start");
    Eigen::VectorXd v(static_cast<Eigen::Index>(q.arraySize()));
    for (std::size_t i = 0; i < q.arraySize(); ++i)
      v(static_cast<Eigen::Index>(i)) = q.at(i).number();
    path.start = v;
  }
  return path;
}

/// Throws a ProjectError for the first validation problem, prefixed with the object's path.
void rethrowProblems(const std::vector<Problem>& problems, const Node& node) {
  if (problems.empty()) return;
  const Problem& p = problems.front();
  throw ProjectError("", node.path() + (p.path.empty() ? "" : "." + p.path),
                     p.message + (problems.size() > 1
                                      ? " (and " + std::to_string(problems.size() - 1) +
                                            " more problem" + (problems.size() > 2 ? "s" : "") + ")"
                                      : ""));
}

Robot readRobot(const Node& node, std::size_t index) {
  node.requireObject({"name", "description", "convention", "gravity", "base", "tool", "joints",
                      "links", "base_name", "tool_name", "base_shapes"});
  Robot r;
  r.name = node.stringOr("name", "robot-" + std::to_string(index + 1));
  r.description = node.stringOr("description", "");
  const std::string conv = node.stringOr("convention", "standard");
  if (conv == "standard")
    r.convention = DhConvention::Standard;
  else if (conv == "modified")
    r.convention = DhConvention::Modified;
  else
    node.key("convention").fail("must be \"standard\" or \"modified\", not \"" + conv + "\"");
  if (node.has("gravity")) r.gravity = node.key("gravity").vector3();
  if (node.has("base")) r.base = readTransform(node.key("base"));
  if (node.has("tool")) r.tool = readTransform(node.key("tool"));
  r.baseName = node.stringOr("base_name", "");
  r.toolName = node.stringOr("tool_name", "");
  if (node.has("base_shapes")) r.baseShapes = readShapes(node.key("base_shapes"));
  if (!node.has("joints")) node.fail("the robot has no \"joints\"");
  const Node joints = node.key("joints");
  for (std::size_t i = 0, n = joints.arraySize(); i < n; ++i) {
    r.joints.push_back(readJoint(joints.at(i), i));
    if (joints.at(i).has("drive")) {
      r.drives.resize(n);
      if (!joints.at(i).key("drive").raw().is_null())
        r.drives[i] = io::readDrive(joints.at(i).key("drive"));
    }
  }
  if (node.has("links")) {
    const Node links = node.key("links");
    for (std::size_t i = 0, n = links.arraySize(); i < n; ++i)
      r.links.push_back(readLink(links.at(i)));
  } else {
    r.links.resize(r.joints.size()); // a purely kinematic robot: massless links
  }
  return r;
}

Waypoint readWaypoint(const Node& node) {
  node.requireObject({"position", "rpy", "constrain", "tolerance", "orientation_tolerance"});
  Waypoint w;
  if (!node.has("position")) node.fail("the waypoint has no \"position\"");
  w.position = node.key("position").vector3();
  if (node.has("rpy")) w.rpy = node.key("rpy").vector3();
  w.constrained = w.rpy ? ComponentMask::fullPose() : ComponentMask::position();
  if (node.has("constrain")) {
    const Node c = node.key("constrain");
    ComponentMask mask;
    for (std::size_t i = 0, n = c.arraySize(); i < n; ++i) {
      const std::string name = c.at(i).string();
      const auto comp = componentFromName(name);
      if (!comp) c.at(i).fail("unknown component \"" + name + "\" (x, y, z, roll, pitch, yaw)");
      mask.set(*comp);
    }
    w.constrained = mask;
  }
  w.tolerance = node.numberOr("tolerance", w.tolerance);
  w.orientationTolerance = node.numberOr("orientation_tolerance", w.orientationTolerance);
  return w;
}

/// {"shape": "box", "min": [..], "max": [..]} or {"shape": "sphere", "centre": [..], "radius": r}.
WorkspaceRegion readRegion(const Node& node) {
  WorkspaceRegion r;
  const std::string shape = node.stringOr("shape", "");
  if (shape == "box") {
    node.requireObject({"shape", "min", "max"});
    if (!node.has("min") || !node.has("max")) node.fail("a box region needs \"min\" and \"max\"");
    r.lower = node.key("min").vector3();
    r.upper = node.key("max").vector3();
  } else if (shape == "sphere") {
    node.requireObject({"shape", "centre", "radius"});
    if (!node.has("centre") || !node.has("radius"))
      node.fail("a sphere region needs \"centre\" and \"radius\"");
    r.shape = WorkspaceRegion::Shape::Sphere;
    r.centre = node.key("centre").vector3();
    r.radius = node.key("radius").number();
  } else {
    node.fail("a region's \"shape\" must be \"box\" or \"sphere\"");
  }
  return r;
}

Task readTask(const Node& node) {
  node.requireObject({"name", "waypoints", "region", "path"});
  Task t;
  t.name = node.stringOr("name", "");
  if (node.has("waypoints")) {
    const Node wps = node.key("waypoints");
    for (std::size_t i = 0, n = wps.arraySize(); i < n; ++i)
      t.waypoints.push_back(readWaypoint(wps.at(i)));
  }
  if (node.has("region")) t.region = readRegion(node.key("region"));
  if (node.has("path")) t.path = readPath(node.key("path"));
  rethrowProblems(validate(t), node);
  return t;
}

json vec(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json inertiaJson(const Eigen::Matrix3d& I) {
  return json{{"ixx", I(0, 0)}, {"iyy", I(1, 1)}, {"izz", I(2, 2)},
              {"ixy", I(0, 1)}, {"ixz", I(0, 2)}, {"iyz", I(1, 2)}};
}

json transformJson(const Eigen::Isometry3d& X) {
  return json{{"xyz", vec(X.translation())}, {"rpy", vec(rpyFromRotation(X.linear()))}};
}

bool isIdentity(const Eigen::Isometry3d& X) {
  return X.matrix().isIdentity(0.0);
}

json shapesJson(const std::vector<Shape>& shapes) {
  json out = json::array();
  for (const Shape& s : shapes) {
    json o = transformJson(s.origin);
    o["type"] = shapeKindName(s.kind);
    if (s.collision) o["collision"] = true;
    switch (s.kind) {
    case Shape::Kind::Mesh:
      o["mesh"] = s.mesh;
      if (s.size != Eigen::Vector3d::Ones()) o["scale"] = vec(s.size);
      break;
    case Shape::Kind::Box: o["size"] = vec(s.size); break;
    case Shape::Kind::Cylinder: o["length"] = s.length; [[fallthrough]];
    case Shape::Kind::Sphere: o["radius"] = s.radius; break;
    }
    if (!s.material.empty()) o["material"] = s.material;
    if (s.hasColor) o["rgba"] = json::array({s.color[0], s.color[1], s.color[2], s.color[3]});
    out.push_back(std::move(o));
  }
  return out;
}

json robotJson(const Robot& r) {
  json out = json::object();
  out["name"] = r.name;
  if (!r.description.empty()) out["description"] = r.description;
  out["convention"] = r.convention == DhConvention::Standard ? "standard" : "modified";
  out["gravity"] = vec(r.gravity);
  if (!isIdentity(r.base)) out["base"] = transformJson(r.base);
  if (!isIdentity(r.tool)) out["tool"] = transformJson(r.tool);
  if (!r.baseName.empty()) out["base_name"] = r.baseName;
  if (!r.toolName.empty()) out["tool_name"] = r.toolName;
  if (!r.baseShapes.empty()) out["base_shapes"] = shapesJson(r.baseShapes);
  json joints = json::array();
  for (std::size_t i = 0; i < r.joints.size(); ++i) {
    const Joint& j = r.joints[i];
    json o = json::object();
    o["name"] = j.name;
    o["type"] = j.isRevolute() ? "revolute" : "prismatic";
    if (j.isRevolute())
      o["d"] = j.d;
    else
      o["theta"] = j.theta;
    o["a"] = j.a;
    o["alpha"] = j.alpha;
    o["sign"] = j.sign;
    o["offset"] = j.offset;
    if (std::isfinite(j.lower) || std::isfinite(j.upper)) // an infinite side as null
      o["limits"] = json::array({io::jsonNumber(j.lower), io::jsonNumber(j.upper)});
    if (std::isfinite(j.velocityLimit)) o["velocity_limit"] = j.velocityLimit;
    if (std::isfinite(j.effortLimit)) o["effort_limit"] = j.effortLimit;
    if (j.damping != 0.0) o["damping"] = j.damping;
    if (j.friction != 0.0) o["friction"] = j.friction;
    if (const Drive* d = r.drive(static_cast<int>(i))) o["drive"] = io::driveJson(*d);
    joints.push_back(std::move(o));
  }
  out["joints"] = std::move(joints);
  json links = json::array();
  for (const Link& l : r.links) {
    json o = json::object();
    if (!l.name.empty()) o["name"] = l.name;
    o["mass"] = l.mass;
    o["com"] = vec(l.com);
    if (!l.inertia.isZero(0.0)) {
      const Eigen::Matrix3d& I = l.inertia;
      o["inertia"] = inertiaJson(I);
    }
    if (!l.shapes.empty()) o["shapes"] = shapesJson(l.shapes);
    links.push_back(std::move(o));
  }
  out["links"] = std::move(links);
  return out;
}

json taskJson(const Task& t) {
  json wps = json::array();
  for (const Waypoint& w : t.waypoints) {
    json o = json::object();
    o["position"] = vec(w.position);
    if (w.rpy) o["rpy"] = vec(*w.rpy);
    const ComponentMask fallback = w.rpy ? ComponentMask::fullPose() : ComponentMask::position();
    if (w.constrained != fallback) {
      json c = json::array();
      for (int i = 0; i < 6; ++i) {
        const auto comp = static_cast<ComponentMask::Component>(i);
        if (w.constrained.has(comp)) c.push_back(componentName(comp));
      }
      o["constrain"] = std::move(c);
    }
    o["tolerance"] = w.tolerance;
    if (w.rpy) o["orientation_tolerance"] = w.orientationTolerance;
    wps.push_back(std::move(o));
  }
  json out{{"name", t.name}, {"waypoints", std::move(wps)}};
  if (const auto& path = t.path) {
    json segments = json::array();
    for (const PathSegment& s : path->segments) {
      json o{{"type", std::string(segmentKindName(s.kind))},
             {"speed", s.law.speed},
             {"acceleration", s.law.acceleration}};
      if (s.law.duration > 0.0) o["duration"] = s.law.duration;
      if (s.law.kind != TimeLawKind::Trapezoid) o["law"] = std::string(timeLaw(s.law.kind).name);
      if (s.kind == SegmentKind::Circ) o["via"] = vec(s.via);
      if (s.blend != 0.0) o["blend"] = s.blend;
      segments.push_back(std::move(o));
    }
    json p{{"segments", std::move(segments)}};
    if (path->payload.mass != 0.0 || !path->payload.com.isZero(0.0) ||
        !path->payload.inertia.isZero(0.0)) {
      p["payload"] = {{"mass", path->payload.mass},
                      {"com", vec(path->payload.com)},
                      {"inertia", inertiaJson(path->payload.inertia)}};
    }
    if (path->start) {
      json q = json::array();
      for (Eigen::Index i = 0; i < path->start->size(); ++i)
        q.push_back((*path->start)(i));
      p["start"] = std::move(q);
    }
    out["path"] = std::move(p);
  }
  if (const auto& r = t.region)
    out["region"] = r->shape == WorkspaceRegion::Shape::Box
                        ? json{{"shape", "box"}, {"min", vec(r->lower)}, {"max", vec(r->upper)}}
                        : json{{"shape", "sphere"}, {"centre", vec(r->centre)}, {"radius", r->radius}};
  return out;
}

} // namespace

ProjectError::ProjectError(std::string where, std::string path, const std::string& message)
    : std::runtime_error((where.empty() ? "" : where + ": ") + (path.empty() ? "" : path + ": ") +
                         message),
      m_where(std::move(where)), m_path(std::move(path)) {}

Project parseProject(const std::string& text, const std::string& sourceName) {
  const json doc = io::parseJson(text, sourceName);
  try {
    const Node root(doc, "", sourceName);
    if (!doc.is_object()) root.fail("a project is a JSON object");
    if (!root.has("schema_version"))
      root.fail("missing \"schema_version\" (is this a project file?)");
    const Node version = root.key("schema_version");
    const double v = version.number();
    if (v != kProjectSchemaVersion)
      version.fail("schema version " + version.raw().dump() +
                   " is not supported (this program reads " +
                   std::to_string(kProjectSchemaVersion) + ")");
    if (root.has("format") && root.key("format").string() != "manipulator-studio")
      root.key("format").fail("is not \"manipulator-studio\"");

    Project project;
    if (root.has("robots")) {
      const Node robots = root.key("robots");
      for (std::size_t i = 0, n = robots.arraySize(); i < n; ++i) {
        const Node node = robots.at(i);
        Robot r = readRobot(node, i);
        rethrowProblems(validate(r), node);
        for (const Robot& other : project.robots)
          if (other.name == r.name)
            node.key("name").fail("two robots are called \"" + r.name + "\"");
        project.robots.push_back(std::move(r));
      }
    }
    if (root.has("task")) project.task = readTask(root.key("task"));
    if (root.has("design") && root.has("designs"))
      root.key("design").fail("a project holds its runs in \"designs\" or its one run in "
                              "\"design\", not both");
    if (root.has("design")) project.designs.push_back(io::readDesignRun(root.key("design")));
    if (root.has("designs")) {
      const Node runs = root.key("designs");
      for (std::size_t i = 0, n = runs.arraySize(); i < n; ++i)
        project.designs.push_back(io::readDesignRun(runs.at(i)));
    }
    // Each run's id is unique in its project: a later run with an earlier one's id (two runs of
    // the same settings in a file written before runs had ids) gets "-2", "-3", ...
    std::set<std::string> ids;
    for (DesignRun& r : project.designs) {
      std::string id = r.id;
      for (int n = 2; ids.count(id); ++n)
        id = r.id + "-" + std::to_string(n);
      r.id = id;
      ids.insert(id);
    }
    for (auto it = doc.begin(); it != doc.end(); ++it)
      if (it.key() != "format" && it.key() != "schema_version" && it.key() != "robots" &&
          it.key() != "task" && it.key() != "design" && it.key() != "designs")
        project.extra[it.key()] = it.value().dump();
    return project;
  } catch (const ProjectError& e) {
    if (!e.where().empty()) throw;
    throw ProjectError(sourceName, e.path(), std::string(e.what()).substr(e.path().size() + 2));
  }
}

Project loadProject(const std::filesystem::path& file) {
  std::string text;
  try {
    text = readFileLimited(file);
  } catch (const std::runtime_error& e) {
    throw ProjectError(file.string(), "", e.what());
  }
  return parseProject(text, file.string());
}

std::string serializeProject(const Project& project) {
  json doc = json::object();
  doc["format"] = "manipulator-studio";
  doc["schema_version"] = kProjectSchemaVersion;
  json robots = json::array();
  for (const Robot& r : project.robots)
    robots.push_back(robotJson(r));
  doc["robots"] = std::move(robots);
  if (!project.task.name.empty() || !project.task.waypoints.empty())
    doc["task"] = taskJson(project.task);
  if (!project.designs.empty()) {
    json runs = json::array();
    for (const DesignRun& run : project.designs)
      runs.push_back(io::designRunJson(run));
    doc["designs"] = std::move(runs);
  }
  for (const auto& [key, value] : project.extra)
    if (key != "design" && key != "designs") doc[key] = json::parse(value);
  return doc.dump(2) + "\n";
}

void saveProject(const Project& project, const std::filesystem::path& file, WriteMode mode) {
  for (std::size_t i = 0; i < project.robots.size(); ++i) {
    const auto problems = validate(project.robots[i]);
    if (!problems.empty())
      throw ProjectError(file.string(), "robots[" + std::to_string(i) + "]",
                         "not saved: " + problems.front().toString());
  }
  try {
    writeFileAtomically(file, serializeProject(project), mode);
  } catch (const FileExistsError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw ProjectError(file.string(), "", e.what());
  }
}

} // namespace ms
