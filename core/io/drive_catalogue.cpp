#include "io/drive_catalogue.hpp"

#include "io/drive_json_detail.hpp"
#include "io/read_file.hpp"
#include "model/validation.hpp"

#include <cmath>
#include <set>
#include <unordered_map>

namespace ms {
namespace io {
namespace {

double priceOf(const Node& node) {
  return node.has("price") ? node.key("price").number() : std::numeric_limits<double>::quiet_NaN();
}

void setPrice(json& o, double price) {
  if (!std::isnan(price)) o["price"] = price;
}

void setText(json& o, const char* key, const std::string& text) {
  if (!text.empty()) o[key] = text;
}

} // namespace

Motor readMotor(const Node& node) {
  node.requireObject({"name", "manufacturer", "kind", "rotor_inertia", "continuous_torque",
                      "peak_torque", "max_speed", "envelope", "mass", "torque_constant", "price",
                      "datasheet"});
  Motor m;
  m.name = node.need("name").string();
  m.manufacturer = node.stringOr("manufacturer", "");
  m.kind = node.stringOr("kind", "");
  m.rotorInertia = node.numberOr("rotor_inertia", 0.0);
  m.continuousTorque = node.need("continuous_torque").number();
  m.peakTorque = node.need("peak_torque").number();
  m.maxSpeed = node.need("max_speed").number();
  if (node.has("envelope")) {
    const Node env = node.key("envelope");
    for (std::size_t k = 0, n = env.arraySize(); k < n; ++k) {
      const Node point = env.at(k);
      if (point.arraySize() != 2) point.fail("expected [speed, torque]");
      m.envelope.emplace_back(point.at(0).number(), point.at(1).number());
    }
  }
  m.mass = node.numberOr("mass", 0.0);
  m.torqueConstant = node.numberOr("torque_constant", 0.0);
  m.price = priceOf(node);
  m.datasheet = node.stringOr("datasheet", "");
  return m;
}

Gearbox readGearbox(const Node& node) {
  node.requireObject({"name", "manufacturer", "kind", "ratio", "efficiency", "inertia",
                      "rated_torque", "peak_torque", "max_input_speed", "mass", "price",
                      "datasheet"});
  Gearbox g;
  g.name = node.need("name").string();
  g.manufacturer = node.stringOr("manufacturer", "");
  g.kind = node.stringOr("kind", "");
  g.ratio = node.need("ratio").number();
  g.efficiency = node.numberOr("efficiency", 1.0);
  g.inertia = node.numberOr("inertia", 0.0);
  g.ratedTorque = node.need("rated_torque").number();
  g.peakTorque = node.need("peak_torque").number();
  g.maxInputSpeed = node.numberOr("max_input_speed", g.maxInputSpeed);
  g.mass = node.numberOr("mass", 0.0);
  g.price = priceOf(node);
  g.datasheet = node.stringOr("datasheet", "");
  return g;
}

Drive readDrive(const Node& node) {
  node.requireObject({"motor", "gearbox", "viscous", "coulomb", "frame", "offset"});
  Drive d;
  d.motor = readMotor(node.need("motor"));
  d.gearbox = readGearbox(node.need("gearbox"));
  d.viscous = node.numberOr("viscous", 0.0);
  d.coulomb = node.numberOr("coulomb", 0.0);
  if (node.has("frame") || node.has("offset")) {
    d.placed = true;
    d.frame = static_cast<int>(node.need("frame").integer(0, kMaxJoints));
    if (node.has("offset")) d.offset = node.key("offset").vector3();
  }
  return d;
}

json motorJson(const Motor& m) {
  json o = json::object();
  o["name"] = m.name;
  setText(o, "manufacturer", m.manufacturer);
  setText(o, "kind", m.kind);
  o["rotor_inertia"] = m.rotorInertia;
  o["continuous_torque"] = m.continuousTorque;
  o["peak_torque"] = m.peakTorque;
  o["max_speed"] = m.maxSpeed;
  if (!m.envelope.empty()) {
    json env = json::array();
    for (const auto& [speed, torque] : m.envelope)
      env.push_back(json::array({speed, torque}));
    o["envelope"] = std::move(env);
  }
  o["mass"] = m.mass;
  if (m.torqueConstant != 0.0) o["torque_constant"] = m.torqueConstant;
  setPrice(o, m.price);
  setText(o, "datasheet", m.datasheet);
  return o;
}

json gearboxJson(const Gearbox& g) {
  json o = json::object();
  o["name"] = g.name;
  setText(o, "manufacturer", g.manufacturer);
  setText(o, "kind", g.kind);
  o["ratio"] = g.ratio;
  o["efficiency"] = g.efficiency;
  o["inertia"] = g.inertia;
  o["rated_torque"] = g.ratedTorque;
  o["peak_torque"] = g.peakTorque;
  if (std::isfinite(g.maxInputSpeed)) o["max_input_speed"] = g.maxInputSpeed;
  o["mass"] = g.mass;
  setPrice(o, g.price);
  setText(o, "datasheet", g.datasheet);
  return o;
}

json driveJson(const Drive& d) {
  json o = json::object();
  o["motor"] = motorJson(d.motor);
  o["gearbox"] = gearboxJson(d.gearbox);
  if (d.viscous != 0.0) o["viscous"] = d.viscous;
  if (d.coulomb != 0.0) o["coulomb"] = d.coulomb;
  if (d.placed) {
    o["frame"] = d.frame;
    o["offset"] = json::array({d.offset.x(), d.offset.y(), d.offset.z()});
  }
  return o;
}

} // namespace io

namespace {

void throwFirst(const std::vector<Problem>& problems, const std::string& sourceName) {
  if (!problems.empty())
    throw ProjectError(sourceName, problems.front().path, problems.front().message);
}

} // namespace

DriveCatalogue parseDriveCatalogue(const std::string& text, const std::string& sourceName) {
  const io::json doc = io::parseJson(text, sourceName);
  const io::Node root(doc, "", sourceName);
  root.requireObject({"format", "version", "motors", "gearboxes"});
  if (root.need("format").string() != kDriveCatalogueFormat)
    root.key("format").fail(std::string("is not \"") + kDriveCatalogueFormat + "\"");
  if (root.need("version").integer(0, 1000000) != kDriveCatalogueVersion)
    root.key("version").fail("version " + root.key("version").raw().dump() +
                             " is not supported (this program reads " +
                             std::to_string(kDriveCatalogueVersion) + ")");
  // Each list's entries read, validated and of unique names.
  const auto readList = [&](const char* key, auto read, auto check, auto& into) {
    if (!root.has(key)) return;
    const io::Node list = root.key(key);
    std::set<std::string> names;
    for (std::size_t i = 0, n = list.arraySize(); i < n; ++i) {
      const io::Node node = list.at(i);
      auto entry = read(node);
      throwFirst(check(entry, node.path()), sourceName);
      if (!names.insert(entry.name).second)
        node.key("name").fail(std::string("two ") + key + " are called \"" + entry.name + "\"");
      into.push_back(std::move(entry));
    }
  };
  DriveCatalogue catalogue;
  readList("motors", io::readMotor, validateMotor, catalogue.motors);
  readList("gearboxes", io::readGearbox, validateGearbox, catalogue.gearboxes);
  return catalogue;
}

DriveCatalogue loadDriveCatalogue(const std::filesystem::path& file) {
  std::string text;
  try {
    text = readFileLimited(file);
  } catch (const std::runtime_error& e) {
    throw ProjectError(file.string(), "", e.what());
  }
  return parseDriveCatalogue(text, file.string());
}

std::string serializeDriveCatalogue(const DriveCatalogue& catalogue) {
  io::json doc = io::json::object();
  doc["format"] = kDriveCatalogueFormat;
  doc["version"] = kDriveCatalogueVersion;
  io::json motors = io::json::array(), gearboxes = io::json::array();
  for (const Motor& m : catalogue.motors)
    motors.push_back(io::motorJson(m));
  for (const Gearbox& g : catalogue.gearboxes)
    gearboxes.push_back(io::gearboxJson(g));
  doc["motors"] = std::move(motors);
  doc["gearboxes"] = std::move(gearboxes);
  return doc.dump(2) + "\n";
}

DriveCatalogue mergeCatalogues(DriveCatalogue a, const DriveCatalogue& b) {
  // By name through an index (linear time: a catalogue may hold a million entries); every entry
  // of that name is replaced, and an entry appended is found by the later ones of `from`.
  auto merge = [](auto& into, const auto& from) {
    std::unordered_map<std::string, std::vector<std::size_t>> at;
    at.reserve(into.size() + from.size());
    for (std::size_t i = 0; i < into.size(); ++i)
      at[into[i].name].push_back(i);
    for (const auto& entry : from) {
      std::vector<std::size_t>& same = at[entry.name];
      for (const std::size_t i : same)
        into[i] = entry;
      if (same.empty()) {
        same.push_back(into.size());
        into.push_back(entry);
      }
    }
  };
  merge(a.motors, b.motors);
  merge(a.gearboxes, b.gearboxes);
  return a;
}

void loadRunCatalogue(DriveTerm& drives) {
  if (!drives.use || drives.catalogue) return;
  static const auto bundled = std::make_shared<const DriveCatalogue>(bundledDriveCatalogue());
  drives.catalogue = drives.catalogueFile.empty()
                         ? bundled
                         : std::make_shared<const DriveCatalogue>(mergeCatalogues(
                               bundledDriveCatalogue(), loadDriveCatalogue(drives.catalogueFile)));
}

} // namespace ms
