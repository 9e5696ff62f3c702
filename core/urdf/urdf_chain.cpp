// The URDF tree as a flat list, and the chain the importer proposes in it (rules in
// urdf_import.hpp). Every walk is a loop over the list, never a recursion: a hostile file may
// hold a chain of tens of thousands of links.

#include "urdf/urdf_import.hpp"
#include "urdf/urdf_model.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <tuple>

namespace ms {
namespace {

std::string lower(std::string s) {
  for (char& c : s)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool moves(const std::string& type) {
  return type != "fixed";
}

/// A moving joint that belongs to a gripper rather than to the arm.
bool grippers(const UrdfTreeLink& l) {
  if (!moves(l.jointType) || l.parent < 0) return false;
  if (l.mimic) return true;
  const std::string name = lower(l.joint);
  for (const char* word : {"finger", "gripper", "jaw", "knuckle"})
    if (name.find(word) != std::string::npos) return true;
  return false;
}

/// Rank of a conventional tool frame name (lower is preferred), or -1. A name matches when it
/// is one of the conventional names or ends with one after '_', '-' or '/', also once a
/// trailing "_link" or "_frame" is taken off ("end_effector_link", "tool_frame").
int toolRank(const std::string& linkName) {
  static const std::array<const char*, 8> kNames = {"tool0", "tcp", "flange", "ee_link",
                                                    "end_effector", "ee", "tool", "eef"};
  const std::string full = lower(linkName);
  std::vector<std::string> forms{full};
  for (const std::string suffix : {"_link", "_frame"})
    if (full.size() > suffix.size() &&
        full.compare(full.size() - suffix.size(), suffix.size(), suffix) == 0)
      forms.push_back(full.substr(0, full.size() - suffix.size()));
  for (std::size_t r = 0; r < kNames.size(); ++r) {
    const std::string n = kNames[r];
    for (const std::string& name : forms) {
      if (name == n) return static_cast<int>(r);
      if (name.size() > n.size() && name.compare(name.size() - n.size(), n.size(), n) == 0) {
        const char before = name[name.size() - n.size() - 1];
        if (before == '_' || before == '-' || before == '/') return static_cast<int>(r);
      }
    }
  }
  return -1;
}

} // namespace

std::string listOf(const std::vector<std::string>& items, std::size_t most) {
  std::string s;
  for (std::size_t i = 0; i < items.size() && i < most; ++i)
    s += (i == 0 ? "" : ", ") + items[i];
  if (items.size() > most) s += " and " + std::to_string(items.size() - most) + " more";
  return s;
}

int UrdfTree::find(const std::string& link) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == link) return static_cast<int>(i);
  return -1;
}

UrdfTree urdfTreeOf(const urdf::ModelInterface& model) {
  UrdfTree tree;
  tree.robotName = model.getName();
  urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) return tree;
  // Depth-first with an explicit stack; children pushed in reverse to keep the file order.
  std::vector<std::tuple<urdf::LinkConstSharedPtr, int, int>> stack{{root, -1, 0}};
  const std::size_t most = model.links_.size();
  while (!stack.empty() && tree.links.size() <= most) {
    const auto [link, parent, depth] = stack.back();
    stack.pop_back();
    UrdfTreeLink l;
    l.name = link->name;
    l.parent = parent;
    l.depth = depth;
    if (const urdf::JointConstSharedPtr& j = link->parent_joint) {
      l.joint = j->name;
      l.jointType = urdfJointTypeName(j->type);
      l.mimic = static_cast<bool>(j->mimic);
    }
    if (link->inertial) {
      l.hasInertial = true;
      l.mass = link->inertial->mass;
    }
    const int index = static_cast<int>(tree.links.size());
    tree.links.push_back(std::move(l));
    for (auto j = link->child_joints.rbegin(); j != link->child_joints.rend(); ++j)
      if (urdf::LinkConstSharedPtr child = model.getLink((*j)->child_link_name))
        stack.emplace_back(child, index, depth + 1);
  }
  return tree;
}

UrdfChain chooseUrdfChainIn(const UrdfTree& tree, const std::string& rootName,
                            const std::string& sourceName) {
  auto fail = [&](const std::string& what) { throw UrdfError(sourceName + ": " + what); };
  if (tree.links.empty()) fail("the model has no root link");
  const int root = rootName.empty() ? 0 : tree.find(rootName);
  if (root < 0) fail("there is no link '" + rootName + "'");
  const int n = static_cast<int>(tree.links.size());

  // Bottom-up (children come after their parents): frames, and whether anything below remains.
  std::vector<char> frame(static_cast<std::size_t>(n), 1), kept(static_cast<std::size_t>(n), 0);
  std::vector<int> keptChildren(static_cast<std::size_t>(n), 0), keptChild(static_cast<std::size_t>(n), -1);
  std::vector<char> movingBelow(static_cast<std::size_t>(n), 0); // an arm joint below the link
  std::vector<char> underGripper(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i) {
    const UrdfTreeLink& l = tree.links[static_cast<std::size_t>(i)];
    underGripper[i] = grippers(l) || (l.parent >= 0 && underGripper[l.parent]);
  }
  for (int i = n - 1; i >= 0; --i) {
    const UrdfTreeLink& l = tree.links[static_cast<std::size_t>(i)];
    const bool isFrame = l.parent >= 0 && !moves(l.jointType) && !(l.mass > 0.0) && frame[i];
    frame[i] = isFrame;
    kept[i] = !isFrame && !underGripper[i];
    if (l.parent >= 0) {
      if (!isFrame) frame[l.parent] = 0; // a parent with a non-frame child is no frame
      if (kept[i]) {
        ++keptChildren[l.parent];
        keptChild[l.parent] = i;
        if (movingBelow[i] || moves(l.jointType)) movingBelow[l.parent] = 1;
      }
    }
  }
  // The subtree of the root: the links whose chain of parents reaches it.
  std::vector<char> inside(static_cast<std::size_t>(n), 0);
  inside[root] = 1;
  for (int i = root + 1; i < n; ++i) {
    const int p = tree.links[static_cast<std::size_t>(i)].parent;
    inside[i] = p >= 0 && inside[p];
  }
  kept[root] = 1;

  UrdfChain chain;
  chain.root = tree.links[static_cast<std::size_t>(root)].name;
  // The arm ends where a moving joint has no other arm joint below it.
  std::vector<int> leaves;
  std::vector<std::string> grippersSetAside;
  for (int i = root; i < n; ++i) {
    if (!inside[i]) continue;
    const UrdfTreeLink& l = tree.links[static_cast<std::size_t>(i)];
    if (i != root && kept[i] && moves(l.jointType) && !movingBelow[i]) leaves.push_back(i);
    if (grippers(l) && !(l.parent >= 0 && underGripper[l.parent]))
      grippersSetAside.push_back("'" + l.joint + "'");
  }
  if (leaves.size() > 1) {
    std::vector<std::string> names, quoted;
    for (int i : leaves) {
      names.push_back(tree.links[static_cast<std::size_t>(i)].name);
      quoted.push_back("'" + names.back() + "'");
    }
    // Where the leaves part: the deepest link above all of them (pairwise, by depth).
    auto up = [&](int i) { return tree.links[static_cast<std::size_t>(i)].parent; };
    auto depth = [&](int i) { return tree.links[static_cast<std::size_t>(i)].depth; };
    int part = leaves.front();
    for (int leaf : leaves) {
      int a = part, b = leaf;
      while (depth(a) > depth(b))
        a = up(a);
      while (depth(b) > depth(a))
        b = up(b);
      while (a != b) {
        a = up(a);
        b = up(b);
      }
      part = a;
    }
    const std::string at = tree.links[static_cast<std::size_t>(part)].name;
    std::vector<std::string> candidates = names;
    candidates.push_back(at);
    throw UrdfAmbiguousTip(sourceName + ": the tip of the arm is ambiguous: below link '" +
                               chain.root + "' the tree has " + std::to_string(names.size()) +
                               " arms, ending at links (" + listOf(quoted, 8) +
                               "), which part at link '" + at +
                               "'; choose the tip link (one of them, or '" + at +
                               "' for the arm without those branches)",
                           std::move(candidates));
  }
  int tip = leaves.empty() ? root : leaves.front();
  // Bodies fixed beyond the last moving joint (a wrist flange, a hand) while they form one line.
  while (keptChildren[tip] == 1)
    tip = keptChild[tip];
  const std::string leafName = tree.links[static_cast<std::size_t>(tip)].name;
  if (keptChildren[tip] > 1)
    chain.notes.push_back("several bodies are fixed to link '" + leafName +
                          "'; the tip is that link (choose one of them as the tip to use it)");

  // A conventional tool frame among the frames fixed to the leaf (directly or through other
  // frames; parents come before children, so one pass marks them).
  std::vector<char> fixedToLeaf(static_cast<std::size_t>(n), 0);
  int best = -1, bestRank = 1000, tied = 0, lastFrame = -1;
  bool line = true; // the frames fixed to the leaf follow one another (no two share a parent)
  std::vector<char> hasFrameChild(static_cast<std::size_t>(n), 0);
  for (int i = tip + 1; i < n; ++i) {
    const int p = tree.links[static_cast<std::size_t>(i)].parent;
    fixedToLeaf[i] = frame[i] && (p == tip || (p >= 0 && fixedToLeaf[p]));
    if (!fixedToLeaf[i]) continue;
    line = line && !hasFrameChild[p];
    hasFrameChild[p] = 1;
    lastFrame = i;
    const int r = toolRank(tree.links[static_cast<std::size_t>(i)].name);
    if (r < 0) continue;
    if (r < bestRank) {
      best = i;
      bestRank = r;
      tied = 1;
    } else if (r == bestRank) {
      ++tied;
    }
  }
  if (best >= 0 && tied == 1) {
    tip = best;
    chain.notes.push_back("the tool is frame '" + tree.links[static_cast<std::size_t>(tip)].name +
                          "', fixed to link '" + leafName + "'");
  } else if (best >= 0) {
    chain.notes.push_back("several tool frames are fixed to link '" + leafName +
                          "'; the tool is that link (choose a frame as the tip to use it)");
  } else if (lastFrame >= 0 && line) {
    tip = lastFrame;
    chain.notes.push_back("the tool is frame '" + tree.links[static_cast<std::size_t>(tip)].name +
                          "', the end of the frames fixed to link '" + leafName + "'");
  }
  chain.tip = tree.links[static_cast<std::size_t>(tip)].name;
  if (!grippersSetAside.empty())
    chain.notes.push_back("the tip was chosen without the gripper joint(s) " +
                          listOf(grippersSetAside) +
                          " (choose a link below them as the tip to make them arm joints)");
  return chain;
}

UrdfTree urdfTree(const std::string& xml, const std::string& sourceName) {
  return urdfTreeOf(*parseUrdfModel(xml, sourceName));
}

UrdfChain chooseUrdfChain(const std::string& xml, const std::string& root,
                          const std::string& sourceName) {
  return chooseUrdfChainIn(urdfTreeOf(*parseUrdfModel(xml, sourceName)), root, sourceName);
}

} // namespace ms
