// URDF text: writing a urdfdom model (our own serialiser, see urdf_model.hpp) and parsing with
// urdfdom, its console messages captured for the error.

#include "urdf/urdf_import.hpp"
#include "urdf/urdf_model.hpp"

#include "io/limits.hpp"
#include "model/robot.hpp"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <string_view>
#include <vector>

namespace ms {
namespace {

std::string number(double v) {
  if (v == 0.0) return "0"; // also -0
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

std::string number(float v) { // colours: the float's own shortest form, not its double's
  char buf[32];
  const auto result = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, result.ptr);
}

std::string numbers(std::initializer_list<double> values) {
  std::string s;
  for (double v : values)
    s += (s.empty() ? "" : " ") + number(v);
  return s;
}

TiXmlElement* add(TiXmlNode* parent, const char* name) {
  return parent->LinkEndChild(new TiXmlElement(name))->ToElement();
}

void addOrigin(TiXmlElement* parent, const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  const Eigen::Matrix3d R = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  const Eigen::Vector3d rpy = rpyFromRotation(R);
  TiXmlElement* e = add(parent, "origin");
  e->SetAttribute("xyz", numbers({pose.position.x, pose.position.y, pose.position.z}));
  e->SetAttribute("rpy", numbers({rpy.x(), rpy.y(), rpy.z()}));
}

void addGeometry(TiXmlElement* parent, const urdf::GeometrySharedPtr& geometry) {
  TiXmlElement* g = add(parent, "geometry");
  if (!geometry) return;
  switch (geometry->type) {
  case urdf::Geometry::SPHERE: {
    const auto& s = static_cast<const urdf::Sphere&>(*geometry);
    add(g, "sphere")->SetAttribute("radius", number(s.radius));
    break;
  }
  case urdf::Geometry::BOX: {
    const auto& b = static_cast<const urdf::Box&>(*geometry);
    add(g, "box")->SetAttribute("size", numbers({b.dim.x, b.dim.y, b.dim.z}));
    break;
  }
  case urdf::Geometry::CYLINDER: {
    const auto& c = static_cast<const urdf::Cylinder&>(*geometry);
    TiXmlElement* e = add(g, "cylinder");
    e->SetAttribute("radius", number(c.radius));
    e->SetAttribute("length", number(c.length));
    break;
  }
  case urdf::Geometry::MESH: {
    const auto& m = static_cast<const urdf::Mesh&>(*geometry);
    TiXmlElement* e = add(g, "mesh");
    e->SetAttribute("filename", m.filename);
    e->SetAttribute("scale", numbers({m.scale.x, m.scale.y, m.scale.z}));
    break;
  }
  }
}

void addLink(TiXmlElement* robot, const urdf::Link& link) {
  TiXmlElement* l = add(robot, "link");
  l->SetAttribute("name", link.name);
  if (link.inertial) {
    const urdf::Inertial& in = *link.inertial;
    TiXmlElement* e = add(l, "inertial");
    addOrigin(e, in.origin);
    add(e, "mass")->SetAttribute("value", number(in.mass));
    TiXmlElement* I = add(e, "inertia");
    I->SetAttribute("ixx", number(in.ixx));
    I->SetAttribute("ixy", number(in.ixy));
    I->SetAttribute("ixz", number(in.ixz));
    I->SetAttribute("iyy", number(in.iyy));
    I->SetAttribute("iyz", number(in.iyz));
    I->SetAttribute("izz", number(in.izz));
  }
  // urdfdom keeps the first visual and collision both alone and in the arrays.
  std::vector<urdf::VisualSharedPtr> visuals = link.visual_array;
  if (visuals.empty() && link.visual) visuals.push_back(link.visual);
  for (const urdf::VisualSharedPtr& v : visuals) {
    TiXmlElement* e = add(l, "visual");
    if (!v->name.empty()) e->SetAttribute("name", v->name);
    addOrigin(e, v->origin);
    addGeometry(e, v->geometry);
    if (!v->material_name.empty()) add(e, "material")->SetAttribute("name", v->material_name);
  }
  std::vector<urdf::CollisionSharedPtr> collisions = link.collision_array;
  if (collisions.empty() && link.collision) collisions.push_back(link.collision);
  for (const urdf::CollisionSharedPtr& c : collisions) {
    TiXmlElement* e = add(l, "collision");
    if (!c->name.empty()) e->SetAttribute("name", c->name);
    addOrigin(e, c->origin);
    addGeometry(e, c->geometry);
  }
}

} // namespace

const char* urdfJointTypeName(int type) {
  switch (type) {
  case urdf::Joint::REVOLUTE: return "revolute";
  case urdf::Joint::CONTINUOUS: return "continuous";
  case urdf::Joint::PRISMATIC: return "prismatic";
  case urdf::Joint::FLOATING: return "floating";
  case urdf::Joint::PLANAR: return "planar";
  case urdf::Joint::FIXED: return "fixed";
  default: break;
  }
  return "unknown";
}

namespace {

void addJoint(TiXmlElement* robot, const urdf::Joint& joint) {
  TiXmlElement* j = add(robot, "joint");
  j->SetAttribute("name", joint.name);
  j->SetAttribute("type", urdfJointTypeName(joint.type));
  add(j, "parent")->SetAttribute("link", joint.parent_link_name);
  add(j, "child")->SetAttribute("link", joint.child_link_name);
  addOrigin(j, joint.parent_to_joint_origin_transform);
  if (joint.type != urdf::Joint::FIXED && joint.type != urdf::Joint::FLOATING)
    add(j, "axis")->SetAttribute("xyz", numbers({joint.axis.x, joint.axis.y, joint.axis.z}));
  if (joint.limits) {
    TiXmlElement* e = add(j, "limit");
    if (joint.type != urdf::Joint::CONTINUOUS) {
      e->SetAttribute("lower", number(joint.limits->lower));
      e->SetAttribute("upper", number(joint.limits->upper));
    }
    e->SetAttribute("effort", number(joint.limits->effort));
    e->SetAttribute("velocity", number(joint.limits->velocity));
  }
  if (joint.dynamics) {
    TiXmlElement* e = add(j, "dynamics");
    e->SetAttribute("damping", number(joint.dynamics->damping));
    e->SetAttribute("friction", number(joint.dynamics->friction));
  }
  if (joint.mimic) {
    TiXmlElement* e = add(j, "mimic");
    e->SetAttribute("joint", joint.mimic->joint_name);
    e->SetAttribute("multiplier", number(joint.mimic->multiplier));
    e->SetAttribute("offset", number(joint.mimic->offset));
  }
}

/// Collects urdfdom's console messages while it parses (console_bridge has one global handler,
/// hence the lock).
class MessageCapture : public console_bridge::OutputHandler {
public:
  MessageCapture() : m_lock(mutex()) { console_bridge::useOutputHandler(this); }
  ~MessageCapture() override { console_bridge::restorePreviousOutputHandler(); }
  MessageCapture(const MessageCapture&) = delete;
  MessageCapture& operator=(const MessageCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) m_errors.push_back(text);
  }
  const std::vector<std::string>& errors() const { return m_errors; }

private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> m_lock;
  std::vector<std::string> m_errors;
};

/// Refuses joints that give a link two parents or close a loop. urdfdom 3.0.1 reports these
/// too, but leaks the cyclic tree it has half built (found by the fuzzer), so they are caught
/// before it sees them.
/// Whether urdfdom reads `text` as `count` finite numbers, as it reads them: one number may
/// have leading white space but nothing after it (a stream read to its end); a vector is
/// numbers separated by spaces.
bool finiteNumbers(const char* text, int count) {
  const auto number = [](std::string_view item) {
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.front())))
      item.remove_prefix(1);
    if (!item.empty() && item.front() == '+') item.remove_prefix(1);
    double v = 0.0;
    const auto [at, error] = std::from_chars(item.data(), item.data() + item.size(), v);
    return !item.empty() && error == std::errc() && at == item.data() + item.size() &&
           std::isfinite(v);
  };
  if (count == 1) return number(text);
  std::string_view s(text);
  int found = 0;
  while (!s.empty()) {
    const std::size_t space = s.find(' ');
    const std::string_view item = s.substr(0, space);
    if (!item.empty()) {
      if (!number(item)) return false;
      ++found;
    }
    s = space == std::string_view::npos ? std::string_view{} : s.substr(space + 1);
  }
  return found == count;
}

/// Every link's <inertial> holds finite numbers where urdfdom reads them (its mass, inertia and
/// origin): urdfdom drops an inertial it cannot read and the link would be imported massless
/// without a word.
void requireInertials(const TiXmlElement& robot, const std::string& sourceName) {
  for (const TiXmlElement* link = robot.FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const TiXmlElement* inertial = link->FirstChildElement("inertial");
    if (!inertial) continue;
    const char* name = link->Attribute("name");
    const std::string where =
        sourceName + ": link '" + (name ? name : "") + "': <inertial>";
    const auto require = [&](const TiXmlElement* e, const char* attribute, int count,
                             bool needed) {
      const char* value = e ? e->Attribute(attribute) : nullptr;
      if (!value) {
        if (needed)
          throw UrdfError(where + " needs <" + (e ? e->ValueStr() : std::string("mass")) + " " +
                          attribute + "=...>");
        return;
      }
      if (!finiteNumbers(value, count))
        throw UrdfError(where + " <" + e->ValueStr() + " " + attribute + "=\"" + value +
                        "\">: " + (count == 1 ? "not a finite number" : "not " +
                                    std::to_string(count) + " finite numbers"));
    };
    const TiXmlElement* mass = inertial->FirstChildElement("mass");
    if (!mass) throw UrdfError(where + " has no <mass value=...>");
    require(mass, "value", 1, true);
    if (const TiXmlElement* inertia = inertial->FirstChildElement("inertia"))
      for (const char* a : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
        require(inertia, a, 1, true);
    if (const TiXmlElement* origin = inertial->FirstChildElement("origin")) {
      require(origin, "xyz", 3, false);
      require(origin, "rpy", 3, false);
    }
  }
}

void requireTree(const TiXmlElement& robot, const std::string& sourceName) {
  std::map<std::string, std::pair<std::string, std::string>> parentOf; // child: joint, parent
  for (const TiXmlElement* j = robot.FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* name = j->Attribute("name");
    if (!parent || !child || !name || !parent->Attribute("link") || !child->Attribute("link"))
      continue; // urdfdom says what is missing
    const std::string childLink = child->Attribute("link");
    const auto [it, added] =
        parentOf.emplace(childLink, std::pair{name, parent->Attribute("link")});
    if (!added)
      throw UrdfError(sourceName + ": link '" + childLink + "' is the child of two joints ('" +
                      it->second.first + "' and '" + name + "'); only a tree can be imported");
  }
  // Each link is walked up towards the root once: a walk stops at a link already known to
  // reach a root, so the check is linear in the links (it was quadratic for long chains).
  std::set<std::string> reachesRoot;
  for (const auto& entry : parentOf) {
    std::vector<std::string> path;
    std::set<std::string> onPath;
    std::string link = entry.first;
    while (!reachesRoot.count(link)) {
      if (!onPath.insert(link).second)
        throw UrdfError(sourceName + ": the joints form a loop through link '" + link +
                        "'; only a tree can be imported");
      path.push_back(link);
      const auto up = parentOf.find(link);
      if (up == parentOf.end()) break; // a root
      link = up->second.second;
    }
    reachesRoot.insert(path.begin(), path.end());
  }
}

} // namespace

std::string writeUrdfXml(const urdf::ModelInterface& model) {
  TiXmlDocument doc;
  doc.LinkEndChild(new TiXmlDeclaration("1.0", "", ""));
  TiXmlElement* robot = add(&doc, "robot");
  robot->SetAttribute("name", model.getName());
  for (const auto& [name, material] : model.materials_) {
    TiXmlElement* m = add(robot, "material");
    m->SetAttribute("name", name);
    const urdf::Color& c = material->color;
    add(m, "color")
        ->SetAttribute("rgba",
                       number(c.r) + " " + number(c.g) + " " + number(c.b) + " " + number(c.a));
    if (!material->texture_filename.empty())
      add(m, "texture")->SetAttribute("filename", material->texture_filename);
  }
  // Tree order from the root (link, its child joints, their subtrees), then anything the tree
  // does not reach (a model whose tree links are not set).
  std::set<std::string> linksDone, jointsDone;
  std::vector<urdf::LinkConstSharedPtr> stack;
  if (model.getRoot()) stack.push_back(model.getRoot());
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    if (!linksDone.insert(link->name).second) continue;
    addLink(robot, *link);
    for (auto j = link->child_joints.rbegin(); j != link->child_joints.rend(); ++j)
      if (const urdf::LinkConstSharedPtr child = model.getLink((*j)->child_link_name))
        stack.push_back(child);
    for (const urdf::JointSharedPtr& j : link->child_joints)
      if (jointsDone.insert(j->name).second) addJoint(robot, *j);
  }
  for (const auto& [name, link] : model.links_)
    if (linksDone.insert(name).second) addLink(robot, *link);
  for (const auto& [name, joint] : model.joints_)
    if (jointsDone.insert(name).second) addJoint(robot, *joint);

  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc.Accept(&printer);
  return printer.Str();
}

namespace {

/// Fails on elements nested deeper than kMaxNestingDepth, before TinyXML (which recurses per
/// level) parses them. Comments, CDATA, declarations and quoted attribute values are skipped.
void checkXmlNesting(const std::string& xml, const std::string& sourceName) {
  int depth = 0, line = 1;
  const std::size_t n = xml.size();
  auto skipPast = [&](std::size_t from, const char* end) {
    const std::size_t at = xml.find(end, from);
    return at == std::string::npos ? n : at + std::strlen(end);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (xml[i] == '\n') ++line;
    if (xml[i] != '<') continue;
    if (xml.compare(i, 4, "<!--") == 0) {
      i = skipPast(i, "-->") - 1;
    } else if (xml.compare(i, 9, "<![CDATA[") == 0) {
      i = skipPast(i, "]]>") - 1;
    } else if (i + 1 < n && (xml[i + 1] == '?' || xml[i + 1] == '!')) {
      i = skipPast(i, ">") - 1;
    } else if (i + 1 < n && xml[i + 1] == '/') {
      --depth;
      i = skipPast(i, ">") - 1;
    } else {
      // An opening tag: to its '>' outside quotes; "/>" closes it at once.
      char quote = 0;
      std::size_t j = i + 1;
      for (; j < n; ++j) {
        if (quote) {
          if (xml[j] == quote) quote = 0;
        } else if (xml[j] == '"' || xml[j] == '\'') {
          quote = xml[j];
        } else if (xml[j] == '>') {
          break;
        }
      }
      const bool selfClosing = j < n && xml[j - 1] == '/';
      if (!selfClosing && ++depth > kMaxNestingDepth)
        throw UrdfError(sourceName + ": elements are nested more than " +
                        std::to_string(kMaxNestingDepth) + " deep (line " +
                        std::to_string(line) + ")");
      i = j;
    }
  }
}

} // namespace

urdf::ModelInterfaceSharedPtr parseUrdfModel(const std::string& xml,
                                             const std::string& sourceName) {
  if (xml.find('\0') != std::string::npos)
    throw UrdfError(sourceName + ": malformed XML: the text contains a NUL character");
  if (xml.size() > kMaxFileBytes)
    throw UrdfError(sourceName + ": the text is " + std::to_string(xml.size()) +
                    " bytes; at most " + std::to_string(kMaxFileBytes) + " are read");
  checkXmlNesting(xml, sourceName);
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error())
    throw UrdfError(sourceName + ": malformed XML" +
                    (doc.ErrorRow() > 0 ? " at line " + std::to_string(doc.ErrorRow()) +
                                              ", column " + std::to_string(doc.ErrorCol())
                                        : std::string()) +
                    ": " + doc.ErrorDesc());
  const TiXmlElement* root = doc.RootElement();
  if (!root) throw UrdfError(sourceName + ": malformed XML: no root element");
  if (root->ValueStr() != "robot")
    throw UrdfError(sourceName + ": the root element is <" + root->ValueStr() +
                    ">, not <robot> (xacro files must be expanded first)");

  requireTree(*root, sourceName);
  requireInertials(*root, sourceName);

  MessageCapture capture;
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    throw UrdfError(sourceName + ": " + e.what());
  }
  if (!model) {
    std::string why;
    for (const std::string& e : capture.errors())
      why += (why.empty() ? "" : "; ") + e;
    throw UrdfError(sourceName + ": " + (why.empty() ? "urdfdom rejects the model" : why));
  }
  return model;
}

} // namespace ms
