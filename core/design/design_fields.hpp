#pragma once
/// \file
/// The design settings' field table: one descriptor per scalar setting of a design run (its
/// name, where it is in the run's JSON, its command-line option, its range, its label and help,
/// how to read and set it in DesignSettings). The project file's reader and writer
/// (io/design_json.cpp), the CLI's `design` options (app/cli_design.cpp) and the Optimisation
/// dock's settings form (ui/design/settings_form.cpp) walk it; the defaults are those of a
/// default DesignSettings.
///
///     for (const SettingsField& f : settingsFields())
///       std::cout << f.name << " = " << fieldText(f, settings) << "\n";
///     applyOverrides(settings, {{settingsField("population"), "40"}});  // "--population 40"
///
/// The list-valued settings (the design space's parameters, the structure's choices, the
/// criteria's use, weights and directions) have their own syntax in each front end and are not
/// fields here. Adding a scalar setting is its member in DesignSettings (or FitnessSettings)
/// and one entry in design_fields.cpp (docs/development.md).

#include "design/design_service.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace ms {

enum class FieldKind {
  Flag,    ///< on or off: JSON true/false, a command-line flag, a check box
  Integer, ///< a whole number in [lower, upper]
  Real,    ///< a finite number in [lower, upper] (or (lower, upper] when lowerOpen)
  Word,    ///< one of `words`: JSON string, a combo box
  Text,    ///< free text (a file name); "" is none
};

/// How a field is stored in its JSON object.
enum class FieldForm {
  Plain,      ///< `key`: value
  /// A switch whose JSON is its group's presence: the group is written when it is on, read as
  /// on when present; when `key` is not empty the group also holds `key`: true, and reading
  /// `key`: false turns it off.
  Presence,
  /// A weight that carries a switch (`switchOf`): `key`: the weight when the switch is on,
  /// null when it is off.
  NullWhenOff,
  NullWhenEmpty, ///< text: `key`: the text, null when empty
  PairFirst,     ///< `key`: [this, the next field's value]
  PairSecond,    ///< the second value of the previous field's pair
  Implied,       ///< no JSON of its own: a switch set by the NullWhenOff field that names it
};

/// A field's value: Flag bool, Integer std::uint64_t (every integer setting is non-negative),
/// Real double, Word and Text std::string.
using FieldValue = std::variant<bool, std::uint64_t, double, std::string>;

struct FieldWord {
  std::string_view name;  ///< in files and on the command line: "weighted"
  std::string_view label; ///< in the window (translated there): "Weighted log indices"
  std::string_view help = {}; ///< a few words for the CLI's help ("" none)
};

struct SettingsField {
  std::string_view name;  ///< "gci.samples": the field's id and its path in problems
  FieldKind kind;
  std::string_view group; ///< the JSON object it is in ("" the run's own): "gci", "path_mode"
  std::string_view key;   ///< its key there ("" for a Presence switch without one)
  FieldForm form;
  /// The command-line option ("" none), e.g. "--gci-samples"; a Flag's option takes no value.
  std::string_view flag;
  /// The switch field this one turns on: given on the command line, a Real turns it on when
  /// above 0 (and off at 0), a Word always; in JSON, see NullWhenOff.
  std::string_view switchOf;
  double lower, upper; ///< Integer and Real: the range, inclusive (but see lowerOpen)
  bool lowerOpen;      ///< Real: lower itself is out of range ("must be positive")
  std::string_view label; ///< in the window (translated there); "" when it has no editor
  std::string_view help;  ///< the CLI's help and the window's tool tip
  std::vector<FieldWord> words; ///< Word: the choices
  FieldValue (*get)(const DesignSettings&);
  void (*set)(DesignSettings&, const FieldValue&);
};

/// The table, in the order of the CLI's help and the JSON writer.
const std::vector<SettingsField>& settingsFields();
/// The field named `name`; nullptr when there is none.
const SettingsField* settingsField(std::string_view name);
/// The field whose command-line option is `flag` ("--population"); nullptr when none.
const SettingsField* settingsFieldByFlag(std::string_view flag);

/// Whether `value` is within `field`'s range and, for a Word, one of its words; nullopt when
/// it is, else what is wrong ("must be at least 2, not 1"; "must be thesis or weighted, not
/// 'x'").
std::optional<std::string> fieldProblem(const SettingsField& field, const FieldValue& value);
/// `text` as a value of `field` (a number in the C locale, a word, "true"/"false" for a Flag).
/// \throws std::invalid_argument saying what is wrong (without the field's name).
FieldValue parseField(const SettingsField& field, std::string_view text);
/// A value of `field` as text, as parseField() reads it back ("0.05", "weighted").
std::string valueText(const SettingsField& field, const FieldValue& value);
/// The value of `field` in `s` as text.
std::string fieldText(const SettingsField& field, const DesignSettings& s);
/// The words of a Word field, "thesis or weighted", for messages and help.
std::string fieldWordList(const SettingsField& field);

/// A setting given by a front end as text: "--population 40" is {population, "40"}.
struct FieldOverride {
  const SettingsField* field;
  std::string text;
};

/// Sets each override in `s`, in order, and turns on (or, a Real at 0, off) the switch it
/// names (SettingsField::switchOf).
/// \throws std::invalid_argument "--population: must be at least 2, not 1" (the field's
/// option, or its name when it has none).
void applyOverrides(DesignSettings& s, const std::vector<FieldOverride>& overrides);

/// The settings of a new run on the template `templateRobot`: `base` when given (structure-free
/// design sets up its own), else the stored run's when it is for this template (a project's
/// latest run: a user refines it), else the defaults; then the overrides.
DesignSettings requestedSettings(const std::string& templateRobot,
                                 const std::optional<DesignRun>& stored,
                                 const std::vector<FieldOverride>& overrides,
                                 const DesignSettings* base = nullptr);

/// The settings of a resumed run: the stored run's, unchanged but for the new total of
/// generations. `changed` names what the front end was asked to change besides (field names or
/// options): a resumed run keeps its settings, so any is refused.
/// \throws std::invalid_argument when the run cannot be resumed (no checkpoint, generations not
/// more than it has run) or `changed` is not empty ("--seed cannot change a resumed run: it
/// keeps its settings").
DesignSettings resumedSettings(const DesignRun& stored, int generations,
                               const std::vector<std::string>& changed);

/// FNV-1a, 64 bits, of `text`: the same on every machine (run ids, checkpoint checksums).
std::uint64_t fnv1a(std::string_view text);

/// The stable id of a run with these settings, "run-" and 12 hex digits: a hash of every
/// setting but the number of generations (a resumed run keeps its id), the same on every
/// machine and in every session. Two runs of one project with the same settings are told
/// apart by uniqueRunId().
std::string designRunId(const DesignSettings& s);
/// `id`, or `id` with "-2", "-3", ... when a run in `runs` other than `self` has it.
std::string uniqueRunId(const std::string& id, const std::vector<DesignRun>& runs,
                        const DesignRun* self = nullptr);

} // namespace ms
