#pragma once
/// \file
/// The design section's JSON for the project reader and writer (internal to io/).

#include "io/design_json.hpp"
#include "io/json_reader.hpp"

namespace ms::io {

json designRunJson(const DesignRun& run);
/// Reads a "design" section at `node` (its path prefixes every error).
DesignRun readDesignRun(const Node& node);

} // namespace ms::io
