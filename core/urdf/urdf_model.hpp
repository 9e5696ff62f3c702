#pragma once
/// \file
/// The URDF conversions at the level of urdfdom's model types, for callers that want to inspect
/// or change the model between conversion and text (urdf_export.hpp and urdf_import.hpp hold
/// the text forms and the conventions).

#include "model/robot.hpp"
#include "urdf/urdf_import.hpp"

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>
#include <vector>

namespace ms {

/// The robot as a urdfdom model (the layout of urdf_export.hpp), with its tree links set.
/// \throws ValidationError if the robot is not valid.
urdf::ModelInterfaceSharedPtr robotToUrdfModel(const Robot& robot);

/// The URDF name of a urdf::Joint type ("revolute", "fixed", ...; "unknown" for UNKNOWN).
const char* urdfJointTypeName(int type);

/// The model as URDF text. This is the one place that serialises URDF: urdfdom 3.0.1's
/// urdf::exportURDF writes 6 significant digits, too few to round-trip a robot, and was removed
/// upstream later. Links and joints are written in tree order from the root.
std::string writeUrdfXml(const urdf::ModelInterface& model);

/// Parses URDF text with urdfdom; urdfdom's own messages go into the error, not to stderr.
/// \throws UrdfError (urdf_import.hpp) for malformed XML or a model urdfdom rejects.
urdf::ModelInterfaceSharedPtr parseUrdfModel(const std::string& xml,
                                             const std::string& sourceName = "<text>");

/// The chosen chain of a parsed model as a robot (the rules of urdf_import.hpp).
/// \throws UrdfError
UrdfImport importUrdfModel(const urdf::ModelInterface& model, const UrdfImportOptions& options,
                           const std::string& sourceName = "<text>");

/// The tree of a parsed model (see urdfTree()).
UrdfTree urdfTreeOf(const urdf::ModelInterface& model);

/// The chain that importUrdfModel() takes without a tip, in a model's tree (see
/// chooseUrdfChain()).
/// \throws UrdfAmbiguousTip, UrdfError
UrdfChain chooseUrdfChainIn(const UrdfTree& tree, const std::string& root,
                            const std::string& sourceName = "<text>");

/// Items of a message joined with ", ", the first `most` of them and "and N more".
std::string listOf(const std::vector<std::string>& items, std::size_t most = 1000);

} // namespace ms
