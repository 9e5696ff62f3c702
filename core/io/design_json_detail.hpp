#pragma once
/// \file
/// The design section's JSON for the project reader and writer (internal to io/).

#include "io/design_json.hpp"
#include "io/json_reader.hpp"

#include "design/design_fields.hpp"

namespace ms::io {

json designRunJson(const DesignRun& run);
/// Reads a "design" section at `node` (its path prefixes every error).
DesignRun readDesignRun(const Node& node);

/// A settings field's value as JSON, and read from JSON (its range checked: a failure names
/// the node's path).
json fieldJson(const SettingsField& field, const FieldValue& value);
FieldValue readField(const SettingsField& field, const Node& node);

} // namespace ms::io
