#pragma once
/// \file
/// URDF import: a chain of revolute, continuous, prismatic and fixed joints, chosen in the URDF
/// tree, as a robot in standard DH.
///
/// Which chain (chooseUrdfChain()):
/// - It runs from a root link (the tree's root unless one is given) to a tip link. Without a
///   given tip, the tree below the root is read without its *frames* (massless links on fixed
///   joints with nothing but frames below them, as `tool0`, `flange`, `base`) and its
///   *grippers* (moving joints with a mimic, or named like a finger, gripper, jaw or knuckle,
///   and all below them). The arm ends at the moving joint with no other moving joint below
///   it; if there is one such joint, the tip is its link, followed down through bodies fixed
///   beyond it while they form a single line (a flange, a hand), and then the conventional tool
///   frame fixed to that link if there is one (`tool0`, then `tcp`, `flange`, `ee_link`,
///   `end_effector`, `ee`, `tool`, `eef`, also as a name's last `_` part and before a trailing
///   `_link` or `_frame`), or else, when the frames fixed to it form one line, the last of
///   them, whatever its name. Bodies fixed elsewhere (a camera on the upper arm) do not count.
///   Several such joints (two arms) make the tip ambiguous: UrdfAmbiguousTip lists them.
///
/// What the chain carries (importUrdf()):
/// - Bodies fixed to a chain link, on or off the chain (a side frame, a camera, a hand fixed
///   beyond the tip) are folded into the body of the moving joint that carries them; bodies
///   before the first moving joint are fixed to the world and dropped.
/// - Moving side branches (fingers, a gripper's jaw beyond the tip) are left out with a note
///   naming them, or carried as fixed bodies at given joint values (UrdfImportOptions).
/// - Notes also name continuous joints (no limits), mimic joints left out, and bodies without
///   mass (a robot with no mass at all has no mass matrix, so DM and DI are undefined).
///
/// How the DH table is recovered (all at q = 0, in the root link's frame, which becomes the
/// world frame):
/// - Fixed joints of the chain are folded into their neighbours: their transforms into the
///   geometry, their links' inertials into the body of the nearest moving joint before them.
#include "model/robot.hpp"

#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace ms {

/// A URDF document that cannot be imported. The message names the source and says what and
/// where: "robot.urdf: joint 'elbow': axis (0,0,0) is zero".
class UrdfError : public std::invalid_argument {
public:
  using std::invalid_argument::invalid_argument;
};

/// The tip cannot be chosen alone: the tree below the root ends in several leaves.
class UrdfAmbiguousTip : public UrdfError {
public:
  UrdfAmbiguousTip(const std::string& what, std::vector<std::string> links)
      : UrdfError(what), candidates(std::move(links)) {}
  std::vector<std::string> candidates; ///< the leaves, then the link where they part
};

/// One link of a URDF tree, as the import dialog shows it.
struct UrdfTreeLink {
  std::string name;
  int parent = -1;            ///< index of the parent link in UrdfTree::links; -1: the root
  int depth = 0;              ///< 0 for the root
  std::string joint;          ///< the joint from the parent ("" for the root)
  std::string jointType;      ///< "revolute", "continuous", "prismatic", "fixed", ...
  bool mimic = false;         ///< the joint mimics another
  double mass = 0.0;          ///< of the link's own inertial (0 without one)
  bool hasInertial = false;
};

/// The whole tree, parents before children (depth-first, children in file order).
struct UrdfTree {
  std::string robotName;
  std::vector<UrdfTreeLink> links;
  int find(const std::string& link) const; ///< index, or -1
};

/// The chain the importer proposes (rules above) and why.
struct UrdfChain {
  std::string root, tip;
  std::vector<std::string> notes; ///< how the tip was chosen, what was set aside
};

/// Options of importUrdf().
struct UrdfImportOptions {
  std::string root; ///< empty: the tree's root
  std::string tip;  ///< empty: chosen as chooseUrdfChain() does
  /// Carry moving side branches (fingers) as fixed bodies, their joints at `branchPositions`
  /// (by joint name; 0 for a joint not named) instead of leaving them out.
  bool carryBranches = false;
  std::map<std::string, double> branchPositions;
};

/// An imported robot with the chain it came from and what the user should know.
struct UrdfImport {
  Robot robot;
  std::string root, tip;
  std::vector<std::string> notes;
};

/// The tree of URDF text, for showing it and choosing a chain.
/// \throws UrdfError for malformed XML or an invalid URDF.
UrdfTree urdfTree(const std::string& xml, const std::string& sourceName = "<text>");

/// The chain from `root` (empty: the tree's root) that the importer takes without a tip.
/// \throws UrdfAmbiguousTip when there are several leaves; UrdfError for a root that is not a
///         link of the tree.
UrdfChain chooseUrdfChain(const std::string& xml, const std::string& root = "",
                          const std::string& sourceName = "<text>");

/// Imports the chosen chain of URDF text; `sourceName` prefixes error messages.
/// \throws UrdfError for malformed XML, an invalid URDF, a root or tip that is not in the tree
///         or a tip not below the root, a floating or planar joint on the chain, a mimic joint
///         on the chain, a zero or non-unit axis (length off 1 by more than 1e-3), reversed
///         limits, an invalid inertial, no moving joint or more than kMaxJoints;
///         UrdfAmbiguousTip when no tip is given and it cannot be chosen.
UrdfImport importUrdf(const std::string& xml, const UrdfImportOptions& options = {},
                      const std::string& sourceName = "<text>");

/// Reads a URDF file and imports it (importUrdf, with the file name in messages).
/// \throws UrdfError, also when the file cannot be read.
UrdfImport importUrdfFile(const std::filesystem::path& file, const UrdfImportOptions& options = {});

/// The robot of importUrdf(xml, {}, sourceName).
Robot robotFromUrdf(const std::string& xml, const std::string& sourceName = "<text>");

/// The robot of importUrdfFile(file).
Robot loadUrdf(const std::filesystem::path& file);

/// The URDF text of a file, read within the file size limit.
/// \throws UrdfError naming the file when it cannot be read.
std::string readUrdfFile(const std::filesystem::path& file);

} // namespace ms
