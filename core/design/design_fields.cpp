#include "design/design_fields.hpp"

#include "model/ui_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>


namespace ms {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxInteger = 18446744073709551615.0; // 2^64 - 1, as a double

/// The member that `Ms...` lead to, e.g. at<&DesignSettings::gci, &GciTerm::samples>(s).
template <auto... Ms, typename S>
auto& at(S& s) {
  return (s .* ... .* Ms);
}

template <auto... Ms>
FieldValue getMember(const DesignSettings& s) {
  const auto& v = at<Ms...>(s);
  using T = std::decay_t<decltype(v)>;
  if constexpr (std::is_same_v<T, bool>) return v;
  else if constexpr (std::is_integral_v<T>) return static_cast<std::uint64_t>(v);
  else if constexpr (std::is_floating_point_v<T>) return static_cast<double>(v);
  else return std::string(v);
}

template <auto... Ms>
void setMember(DesignSettings& s, const FieldValue& value) {
  auto& v = at<Ms...>(s);
  using T = std::decay_t<decltype(v)>;
  if constexpr (std::is_same_v<T, bool>) v = std::get<bool>(value);
  else if constexpr (std::is_integral_v<T>) v = static_cast<T>(std::get<std::uint64_t>(value));
  else if constexpr (std::is_floating_point_v<T>) v = std::get<double>(value);
  else v = std::get<std::string>(value);
}

std::vector<FieldWord> algorithmWords() {
  std::vector<FieldWord> out;
  for (const AlgorithmInfo& a : algorithms())
    out.push_back({a.name, a.label, a.help});
  return out;
}

std::vector<SettingsField> makeTable() {
  using K = FieldKind;
  using F = FieldForm;
  constexpr double kMaxCount = 1 << 24;
  return {
      {"algorithm", K::Word, "", "algorithm", F::Plain, "--algorithm", "", 0, 0, false, "",
       "the design algorithm", algorithmWords(),
       [](const DesignSettings& s) -> FieldValue { return std::string(algorithmName(s.algorithm)); },
       [](DesignSettings& s, const FieldValue& v) {
         s.algorithm = *algorithmFromName(std::get<std::string>(v));
       }},
      {"template", K::Text, "", "template", F::Plain, "", "", 0, 0, false, "",
       "the robot the design starts from", {}, getMember<&DesignSettings::templateRobot>,
       setMember<&DesignSettings::templateRobot>},
      {"fitness", K::Word, "", "fitness", F::Plain, "--fitness", "", 0, 0, false,
       MS_UI_TEXT("ms::ui::DesignPanel", "&Fitness:"),
       "the fitness (the thesis' stops telling designs apart once QEP is 0, the weighted form "
       "keeps rewarding the indices)",
       {{"thesis", MS_UI_TEXT("ms::ui::DesignPanel", "Thesis, Eq. 3.3.2"), "(Eq. 3.3.2)"},
        {"weighted", MS_UI_TEXT("ms::ui::DesignPanel", "Weighted log indices")}},
       [](const DesignSettings& s) -> FieldValue { return std::string(fitnessName(s.fitness)); },
       [](DesignSettings& s, const FieldValue& v) {
         s.fitness = *fitnessFromName(std::get<std::string>(v));
       }},
      {"population", K::Integer, "", "population", F::Plain, "--population", "", 2, kMaxCount,
       false, MS_UI_TEXT("ms::ui::DesignPanel", "&Population:"),
       "individuals per generation", {}, getMember<&DesignSettings::population>,
       setMember<&DesignSettings::population>},
      {"generations", K::Integer, "", "generations", F::Plain, "--generations", "", 1, kMaxCount,
       false, MS_UI_TEXT("ms::ui::DesignPanel", "&Generations:"), "generations", {},
       getMember<&DesignSettings::generations>, setMember<&DesignSettings::generations>},
      {"seed", K::Integer, "", "seed", F::Plain, "--seed", "", 0, kMaxInteger, false,
       MS_UI_TEXT("ms::ui::DesignPanel", "S&eed:"),
       "random seed; the result is the same at any thread count", {},
       getMember<&DesignSettings::seed>, setMember<&DesignSettings::seed>},
      {"seeded", K::Flag, "", "seeded", F::Plain, "--seeded", "", 0, 0, false,
       MS_UI_TEXT("ms::ui::DesignPanel", "Seed with the template"),
       "put the template robot into the first generation", {},
       getMember<&DesignSettings::seeded>, setMember<&DesignSettings::seeded>},

      {"gci.use", K::Flag, "gci", "use", F::Presence, "", "", 0, 0, false,
       MS_UI_TEXT("ms::ui::DesignPanel", "GCI over the workspace"),
       "Gosselin and Angeles' global conditioning index (the mean of 1/CN over joint space, in "
       "the task region when the task has one): a term of the weighted fitness and an objective "
       "of NSGA-II",
       {}, getMember<&DesignSettings::gci, &GciTerm::use>,
       setMember<&DesignSettings::gci, &GciTerm::use>},
      {"gci.weight", K::Real, "gci", "weight", F::Plain, "--gci", "gci.use", 0, kInf, false,
       "",
       "add the GCI over the workspace (or the task's region) with this weight: a term of the "
       "weighted fitness, an objective of NSGA-II",
       {}, getMember<&DesignSettings::gci, &GciTerm::weight>,
       setMember<&DesignSettings::gci, &GciTerm::weight>},
      {"gci.samples", K::Integer, "gci", "samples", F::Plain, "--gci-samples", "",
       static_cast<double>(kMinGciSamples), static_cast<double>(kMaxGciSamples), false,
       "",
       "joint-space samples of the GCI per design", {},
       getMember<&DesignSettings::gci, &GciTerm::samples>,
       setMember<&DesignSettings::gci, &GciTerm::samples>},

      {"path.use", K::Flag, "path_mode", "", F::Presence, "--path", "", 0, 0, false,
       MS_UI_TEXT("ms::ui::DesignPanel", "Judge each design on the task's timed path"),
       "path mode: judge each design on the task's timed path (feasibility as a constraint of "
       "the weighted fitness or an objective of NSGA-II, the path's index means)",
       {}, getMember<&DesignSettings::path, &PathTerm::use>,
       setMember<&DesignSettings::path, &PathTerm::use>},
      {"path.time_step", K::Real, "path_mode", "time_step", F::Plain, "--path-dt", "", 0, 10,
       true, "",
       "time step of path mode in seconds", {},
       getMember<&DesignSettings::path, &PathTerm::timeStep>,
       setMember<&DesignSettings::path, &PathTerm::timeStep>},

      {"drives.use", K::Flag, "drives", "", F::Presence, "", "", 0, 0, false,
       MS_UI_TEXT("ms::ui::DesignPanel", "Size drives, minimise"),
       "path mode: each design's lightest drives from the catalogue that pass every check with "
       "the margin; their total mass or worst utilisation becomes a term of the weighted fitness "
       "or an objective of NSGA-II",
       {}, getMember<&DesignSettings::drives, &DriveTerm::use>,
       setMember<&DesignSettings::drives, &DriveTerm::use>},
      {"drives.objective", K::Word, "drives", "objective", F::Plain, "--drives", "drives.use", 0,
       0, false, "",
       "path mode: size each design's drives from the catalogue and minimise their total mass "
       "or worst utilisation, a term of the weighted fitness and an objective of NSGA-II",
       {{"mass", MS_UI_TEXT("ms::ui::DesignPanel", "drive mass")},
        {"utilisation", MS_UI_TEXT("ms::ui::DesignPanel", "worst utilisation")}},
       [](const DesignSettings& s) -> FieldValue {
         return std::string(driveObjectiveName(s.drives.objective));
       },
       [](DesignSettings& s, const FieldValue& v) {
         s.drives.objective = *driveObjectiveFromName(std::get<std::string>(v));
       }},
      {"drives.weight", K::Real, "drives", "weight", F::Plain, "--drive-weight", "", 0, kInf,
       false, "", "weight of the drives' term", {},
       getMember<&DesignSettings::drives, &DriveTerm::weight>,
       setMember<&DesignSettings::drives, &DriveTerm::weight>},
      {"drives.margin", K::Real, "drives", "margin", F::Plain, "--drive-margin", "", 0, kInf,
       false, "", "safety margin of the drive sizing", {},
       getMember<&DesignSettings::drives, &DriveTerm::margin>,
       setMember<&DesignSettings::drives, &DriveTerm::margin>},
      {"drives.catalogue", K::Text, "drives", "catalogue", F::NullWhenEmpty, "--catalogue", "",
       0, 0, false, "", "a drive catalogue file added to the bundled one (for --drives)", {},
       getMember<&DesignSettings::drives, &DriveTerm::catalogueFile>,
       setMember<&DesignSettings::drives, &DriveTerm::catalogueFile>},

      {"structure.prismatic_lower", K::Real, "structure", "prismatic_limits", F::PairFirst, "",
       "", -kInf, kInf, false, "", "the lower limit of a joint made prismatic [m]", {},
       getMember<&DesignSettings::prismaticLower>, setMember<&DesignSettings::prismaticLower>},
      {"structure.prismatic_upper", K::Real, "structure", "prismatic_limits", F::PairSecond, "",
       "", -kInf, kInf, false, "", "the upper limit of a joint made prismatic [m]", {},
       getMember<&DesignSettings::prismaticUpper>, setMember<&DesignSettings::prismaticUpper>},
      {"structure.revolute_lower", K::Real, "structure", "revolute_limits", F::PairFirst, "", "",
       -kInf, kInf, false, "", "the lower limit of a joint made revolute [rad]", {},
       getMember<&DesignSettings::revoluteLower>, setMember<&DesignSettings::revoluteLower>},
      {"structure.revolute_upper", K::Real, "structure", "revolute_limits", F::PairSecond, "",
       "", -kInf, kInf, false, "", "the upper limit of a joint made revolute [rad]", {},
       getMember<&DesignSettings::revoluteUpper>, setMember<&DesignSettings::revoluteUpper>},
      {"structure.share", K::Real, "structure", "share", F::Plain, "", "", 0, 1, true, "",
       "the selection's share per structure", {}, getMember<&DesignSettings::structureShare>,
       setMember<&DesignSettings::structureShare>},
      {"structure.joints", K::Flag, "structure", "", F::Implied, "", "", 0, 0, false,
       MS_UI_TEXT("ms::ui::DesignPanel", "prefer fewer joints"),
       "the number of joints as a term of the weighted fitness or an objective of NSGA-II", {},
       getMember<&DesignSettings::structure, &StructureTerm::joints>,
       setMember<&DesignSettings::structure, &StructureTerm::joints>},
      {"structure.joints_weight", K::Real, "structure", "joints_weight", F::NullWhenOff,
       "--joints-weight", "structure.joints", 0, kInf, false, "",
       "the number of joints as a term (weighted fitness) or objective (NSGA-II)", {},
       getMember<&DesignSettings::structure, &StructureTerm::jointsWeight>,
       setMember<&DesignSettings::structure, &StructureTerm::jointsWeight>},
      {"structure.closed_form", K::Flag, "structure", "", F::Implied, "", "", 0, 0, false,
       MS_UI_TEXT("ms::ui::DesignPanel", "prefer closed-form IK"),
       "a design whose IK for the task is not closed form scores 1 more (weighted fitness) or is "
       "dominated (NSGA-II)",
       {}, getMember<&DesignSettings::structure, &StructureTerm::closedForm>,
       setMember<&DesignSettings::structure, &StructureTerm::closedForm>},
      {"structure.closed_form_weight", K::Real, "structure", "closed_form_weight",
       F::NullWhenOff, "--closed-form-weight", "structure.closed_form", 0, kInf, false, "",
       "no closed-form IK for the task as a term or objective", {},
       getMember<&DesignSettings::structure, &StructureTerm::closedFormWeight>,
       setMember<&DesignSettings::structure, &StructureTerm::closedFormWeight>},
  };
}

/// The shortest text that reads back as `v`.
std::string number(double v) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return error == std::errc() ? std::string(buffer, end) : std::to_string(v);
}

std::string rangeText(const SettingsField& f) {
  const bool integer = f.kind == FieldKind::Integer;
  const auto text = [&](double v) {
    return integer ? std::to_string(static_cast<unsigned long long>(v)) : number(v);
  };
  if (std::isinf(f.upper) || f.upper >= kMaxInteger)
    return "must be " + std::string(integer ? "a whole number " : "") +
           (f.lowerOpen ? "above " : "at least ") + text(f.lower);
  return "must be " + std::string(integer ? "a whole number " : "") +
         (f.lowerOpen ? "above " + text(f.lower) + " and at most " + text(f.upper)
                      : "from " + text(f.lower) + " to " + text(f.upper));
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
    s.remove_suffix(1);
  return s;
}

} // namespace

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

const std::vector<SettingsField>& settingsFields() {
  static const std::vector<SettingsField> table = makeTable();
  return table;
}

const SettingsField* settingsField(std::string_view name) {
  for (const SettingsField& f : settingsFields())
    if (f.name == name) return &f;
  return nullptr;
}

const SettingsField* settingsFieldByFlag(std::string_view flag) {
  if (flag.empty()) return nullptr;
  for (const SettingsField& f : settingsFields())
    if (f.flag == flag) return &f;
  return nullptr;
}

std::string fieldWordList(const SettingsField& field) {
  std::string out;
  for (std::size_t i = 0; i < field.words.size(); ++i)
    out += (i == 0 ? "" : i + 1 == field.words.size() ? " or " : ", ") +
           std::string(field.words[i].name);
  return out;
}

std::optional<std::string> fieldProblem(const SettingsField& f, const FieldValue& value) {
  switch (f.kind) {
  case FieldKind::Flag:
  case FieldKind::Text: return std::nullopt;
  case FieldKind::Word: {
    const std::string& w = std::get<std::string>(value);
    if (std::any_of(f.words.begin(), f.words.end(), [&](const FieldWord& x) { return x.name == w; }))
      return std::nullopt;
    return "must be " + fieldWordList(f) + ", not '" + w + "'";
  }
  case FieldKind::Integer: {
    const auto v = std::get<std::uint64_t>(value);
    const double d = static_cast<double>(v);
    if (d < f.lower || d > f.upper) return rangeText(f) + ", not " + std::to_string(v);
    return std::nullopt;
  }
  case FieldKind::Real: {
    const double v = std::get<double>(value);
    if (!std::isfinite(v)) return "must be a finite number";
    if (v < f.lower || (f.lowerOpen && v == f.lower) || v > f.upper)
      return rangeText(f) + ", not " + number(v);
    return std::nullopt;
  }
  }
  return std::nullopt;
}

FieldValue parseField(const SettingsField& f, std::string_view text) {
  text = trimmed(text);
  FieldValue value;
  switch (f.kind) {
  case FieldKind::Flag:
    if (text == "true" || text == "1" || text == "on") value = true;
    else if (text == "false" || text == "0" || text == "off") value = false;
    else throw std::invalid_argument("must be true or false, not '" + std::string(text) + "'");
    break;
  case FieldKind::Integer: {
    std::uint64_t v = 0;
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || end != text.data() + text.size() || error == std::errc::invalid_argument) {
      double d = 0.0; // a number, but not a whole non-negative one
      const auto [e2, err2] = std::from_chars(text.data(), text.data() + text.size(), d);
      if (!text.empty() && err2 == std::errc() && e2 == text.data() + text.size())
        throw std::invalid_argument(rangeText(f) + ", not " + std::string(text));
      throw std::invalid_argument("expected a whole number, not '" + std::string(text) + "'");
    }
    if (error == std::errc::result_out_of_range)
      throw std::invalid_argument(rangeText(f) + ", not " + std::string(text));
    value = v;
    break;
  }
  case FieldKind::Real: {
    double v = 0.0;
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || end != text.data() + text.size() || error != std::errc())
      throw std::invalid_argument("expected a number, not '" + std::string(text) + "'");
    value = v;
    break;
  }
  case FieldKind::Word:
  case FieldKind::Text: value = std::string(text); break;
  }
  if (const auto problem = fieldProblem(f, value)) throw std::invalid_argument(*problem);
  return value;
}

std::string fieldText(const SettingsField& f, const DesignSettings& s) {
  return valueText(f, f.get(s));
}

std::string valueText(const SettingsField& f, const FieldValue& v) {
  switch (f.kind) {
  case FieldKind::Flag: return std::get<bool>(v) ? "true" : "false";
  case FieldKind::Integer: return std::to_string(std::get<std::uint64_t>(v));
  case FieldKind::Real: return number(std::get<double>(v));
  case FieldKind::Word:
  case FieldKind::Text: return std::get<std::string>(v);
  }
  return {};
}

void applyOverrides(DesignSettings& s, const std::vector<FieldOverride>& overrides) {
  for (const FieldOverride& o : overrides) {
    const SettingsField& f = *o.field;
    FieldValue value;
    try {
      value = parseField(f, o.text);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string(f.flag.empty() ? f.name : f.flag) + ": " + e.what());
    }
    f.set(s, value);
    if (!f.switchOf.empty()) {
      const SettingsField& sw = *settingsField(f.switchOf);
      sw.set(s, f.kind == FieldKind::Real ? std::get<double>(value) > 0.0 : true);
    }
  }
}

DesignSettings requestedSettings(const std::string& templateRobot,
                                 const std::optional<DesignRun>& stored,
                                 const std::vector<FieldOverride>& overrides,
                                 const DesignSettings* base) {
  DesignSettings s;
  if (base)
    s = *base;
  else if (stored &&
           (stored->settings.templateRobot.empty() || stored->settings.templateRobot == templateRobot))
    s = stored->settings;
  s.templateRobot = templateRobot;
  applyOverrides(s, overrides);
  return s;
}

DesignSettings resumedSettings(const DesignRun& stored, int generations,
                               const std::vector<std::string>& changed) {
  if (!stored.checkpoint)
    throw std::invalid_argument("the design run has no checkpoint (only " +
                                algorithmTitlesWhere(&AlgorithmInfo::resumable) +
                                " runs can be resumed)");
  if (!changed.empty())
    throw std::invalid_argument(changed.front() +
                                " cannot change a resumed run: it keeps its settings");
  DesignSettings s = stored.settings;
  s.generations = generations;
  return s;
}

std::string designRunId(const DesignSettings& s) {
  // Every setting by name and value, the lists in their order: a text that changes when any
  // setting does, generations left out.
  std::ostringstream text;
  for (const SettingsField& f : settingsFields())
    if (f.name != "generations") text << f.name << '=' << fieldText(f, s) << ';';
  for (const DesignParameter& p : s.parameters)
    text << p.name() << '[' << number(p.lower) << ',' << number(p.upper) << "];";
  for (const DesignChoice& c : s.choices) {
    text << c.name() << '{';
    for (double v : c.values)
      text << number(v) << ',';
    text << "};";
  }
  for (std::size_t k = 0; k < kIndexCount; ++k)
    text << indexName(kAllIndices[k]) << ':' << s.useIndex[k] << ',' << number(s.weights[k])
         << ',' << betterName(s.directions[k]) << ';';
  char id[24];
  std::snprintf(id, sizeof id, "run-%012llx",
                static_cast<unsigned long long>(fnv1a(text.str()) >> 16));
  return id;
}

std::string uniqueRunId(const std::string& id, const std::vector<DesignRun>& runs,
                        const DesignRun* self) {
  const auto taken = [&](const std::string& candidate) {
    return std::any_of(runs.begin(), runs.end(), [&](const DesignRun& r) {
      return &r != self && r.id == candidate;
    });
  };
  if (!taken(id)) return id;
  for (int n = 2;; ++n)
    if (const std::string candidate = id + "-" + std::to_string(n); !taken(candidate))
      return candidate;
}

} // namespace ms
