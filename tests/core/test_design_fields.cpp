// The design settings' field table: every field reads back what it writes (as text and through
// the project file), keeps its range, and the merge, resume and id rules built on it.

#include "design/design_fields.hpp"
#include "io/design_json.hpp"
#include "test_support.hpp"

#include <cmath>
#include <set>

namespace ms::test {
namespace {

/// The message of what `f` throws ("" when it does not).
template <typename F> std::string errorOf(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return {};
}

/// A value of `f` unlike the default `d`, within range.
FieldValue otherValue(const SettingsField& f, const FieldValue& d) {
  switch (f.kind) {
  case FieldKind::Flag: return !std::get<bool>(d);
  case FieldKind::Integer: return std::get<std::uint64_t>(d) + 3;
  case FieldKind::Real: {
    const double v = std::get<double>(d);
    const double other = v * 0.5 + 0.125; // inside every range of the table (a share, a step)
    return other == v ? v + 0.25 : other;
  }
  case FieldKind::Word:
    for (const FieldWord& w : f.words)
      if (w.name != std::get<std::string>(d)) return std::string(w.name);
    return d;
  case FieldKind::Text: return std::string("catalogue-ä b.json");
  }
  return d;
}

/// Settings with every switch on and every field away from its default.
DesignSettings everyFieldChanged() {
  DesignSettings s;
  for (const SettingsField& f : settingsFields())
    if (f.kind != FieldKind::Flag) f.set(s, otherValue(f, f.get(DesignSettings{})));
  for (const SettingsField& f : settingsFields())
    if (f.kind == FieldKind::Flag) f.set(s, true);
  s.templateRobot = "arm";
  return s;
}

TEST(DesignFields, TheTableIsWellFormed) {
  std::set<std::string_view> names, flags;
  const std::vector<SettingsField>& fields = settingsFields();
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const SettingsField& f = fields[i];
    EXPECT_TRUE(names.insert(f.name).second) << f.name << " twice";
    if (!f.flag.empty()) {
      EXPECT_TRUE(flags.insert(f.flag).second) << f.flag << " twice";
    }
    EXPECT_EQ(settingsField(f.name), &f);
    if (!f.switchOf.empty()) {
      ASSERT_NE(settingsField(f.switchOf), nullptr) << f.name;
      EXPECT_EQ(settingsField(f.switchOf)->kind, FieldKind::Flag) << f.name;
    }
    if (f.form == FieldForm::NullWhenOff) {
      EXPECT_FALSE(f.switchOf.empty()) << f.name;
    }
    if (f.form == FieldForm::PairFirst) {
      ASSERT_LT(i + 1, fields.size());
      EXPECT_EQ(fields[i + 1].form, FieldForm::PairSecond) << f.name;
      EXPECT_EQ(fields[i + 1].key, f.key) << f.name;
    }
    if (f.kind == FieldKind::Word) {
      EXPECT_FALSE(f.words.empty()) << f.name;
    }
    // The default is a value of the field.
    EXPECT_EQ(fieldProblem(f, f.get(DesignSettings{})), std::nullopt) << f.name;
  }
  EXPECT_EQ(settingsField("nonsense"), nullptr);
  EXPECT_EQ(settingsFieldByFlag("--population"), settingsField("population"));
  EXPECT_EQ(settingsFieldByFlag(""), nullptr);
}

TEST(DesignFields, EveryFieldReadsBackItsText) {
  const DesignSettings changed = everyFieldChanged();
  for (const SettingsField& f : settingsFields()) {
    DesignSettings s;
    f.set(s, parseField(f, fieldText(f, changed)));
    EXPECT_EQ(fieldText(f, s), fieldText(f, changed)) << f.name;
    EXPECT_TRUE(f.get(s) == f.get(changed)) << f.name;
  }
}

TEST(DesignFields, EveryFieldReadsBackThroughTheProjectFile) {
  DesignRun run;
  run.settings = everyFieldChanged();
  run.settings.choices.push_back({ChoiceKind::Joints, 0, {2.0, 3.0}});
  const DesignRun back = designRunFromJson(designRunToJson(run));
  for (const SettingsField& f : settingsFields())
    EXPECT_TRUE(f.get(back.settings) == f.get(run.settings))
        << f.name << ": " << fieldText(f, back.settings) << " for " << fieldText(f, run.settings);
  ASSERT_EQ(back.settings.choices.size(), 1u);
  // And with every switch off: the switches stay off, their groups are not written.
  DesignRun off;
  const DesignRun offBack = designRunFromJson(designRunToJson(off));
  for (const SettingsField& f : settingsFields())
    EXPECT_TRUE(f.get(offBack.settings) == f.get(off.settings)) << f.name;
  const std::string text = designRunToJson(off);
  for (const char* group : {"\"gci\"", "\"path_mode\"", "\"drives\"", "\"structure\""})
    EXPECT_EQ(text.find(group), std::string::npos) << group << " in " << text;
}

TEST(DesignFields, FilesWrittenBeforeTheTableReadAsBefore) {
  // The settings as the writer before the field table wrote them.
  const DesignRun r = designRunFromJson(R"({
    "algorithm": "nsga2", "template": "arm", "fitness": "weighted", "population": 12,
    "generations": 7, "seed": 18446744073709551615, "seeded": true,
    "gci": {"use": true, "weight": 2.5, "samples": 128},
    "path_mode": {"time_step": 0.02},
    "drives": {"objective": "utilisation", "weight": 0.5, "margin": 0.3, "catalogue": null},
    "structure": {"choices": [{"name": "joints", "values": [2, 3]}],
                  "prismatic_limits": [0, 0.8], "revolute_limits": [-1, 1], "share": 0.25,
                  "joints_weight": null, "closed_form_weight": 0.75}})");
  const DesignSettings& s = r.settings;
  EXPECT_EQ(s.algorithm, Algorithm::Nsga2);
  EXPECT_EQ(s.templateRobot, "arm");
  EXPECT_EQ(s.fitness, FitnessForm::Weighted);
  EXPECT_EQ(s.population, 12);
  EXPECT_EQ(s.generations, 7);
  EXPECT_EQ(s.seed, 18446744073709551615ull);
  EXPECT_TRUE(s.seeded);
  EXPECT_TRUE(s.gci.use);
  EXPECT_EQ(s.gci.weight, 2.5);
  EXPECT_EQ(s.gci.samples, 128);
  EXPECT_TRUE(s.path.use);
  EXPECT_EQ(s.path.timeStep, 0.02);
  EXPECT_TRUE(s.drives.use);
  EXPECT_EQ(s.drives.objective, DriveTerm::Objective::Utilisation);
  EXPECT_EQ(s.drives.weight, 0.5);
  EXPECT_EQ(s.drives.margin, 0.3);
  EXPECT_EQ(s.drives.catalogueFile, "");
  EXPECT_EQ(s.prismaticUpper, 0.8);
  EXPECT_EQ(s.revoluteLower, -1.0);
  EXPECT_EQ(s.structureShare, 0.25);
  EXPECT_FALSE(s.structure.joints);
  EXPECT_TRUE(s.structure.closedForm);
  EXPECT_EQ(s.structure.closedFormWeight, 0.75);
  // "gci" with "use": false keeps the term off; a missing "use" means on.
  EXPECT_FALSE(designRunFromJson(R"({"gci": {"use": false}})").settings.gci.use);
  EXPECT_TRUE(designRunFromJson(R"({"gci": {}})").settings.gci.use);
  // An unknown key in a group is named.
  const std::string error = errorOf([] { designRunFromJson(R"({"path_mode": {"dt": 1}})"); });
  EXPECT_NE(error.find("design.path_mode.dt: unknown key"), std::string::npos) << error;
}

TEST(DesignFields, RangesAreCheckedAtTheirEdges) {
  const SettingsField& population = *settingsField("population");
  EXPECT_NO_THROW(parseField(population, "2"));
  EXPECT_NO_THROW(parseField(population, "16777216"));
  EXPECT_EQ(errorOf([&] { parseField(population, "1"); }),
            "must be a whole number from 2 to 16777216, not 1");
  EXPECT_THROW(parseField(population, "16777217"), std::invalid_argument);
  EXPECT_EQ(errorOf([&] { parseField(population, "-3"); }),
            "must be a whole number from 2 to 16777216, not -3");
  EXPECT_EQ(errorOf([&] { parseField(population, "2.5"); }),
            "must be a whole number from 2 to 16777216, not 2.5");
  EXPECT_EQ(errorOf([&] { parseField(population, "many"); }),
            "expected a whole number, not 'many'");
  const SettingsField& step = *settingsField("path.time_step");
  EXPECT_THROW(parseField(step, "0"), std::invalid_argument); // lower bound open
  EXPECT_NO_THROW(parseField(step, "1e-9"));
  EXPECT_NO_THROW(parseField(step, "10"));
  EXPECT_EQ(errorOf([&] { parseField(step, "10.000001"); }),
            "must be above 0 and at most 10, not 10.000001");
  EXPECT_EQ(errorOf([&] { parseField(step, "nan"); }), "must be a finite number");
  EXPECT_EQ(errorOf([&] { parseField(step, "inf"); }), "must be a finite number");
  const SettingsField& seed = *settingsField("seed");
  EXPECT_EQ(std::get<std::uint64_t>(parseField(seed, "18446744073709551615")),
            18446744073709551615ull);
  EXPECT_EQ(errorOf([&] { parseField(seed, "18446744073709551616"); }),
            "must be a whole number at least 0, not 18446744073709551616");
  const SettingsField& margin = *settingsField("drives.margin");
  EXPECT_NO_THROW(parseField(margin, "0"));
  EXPECT_EQ(errorOf([&] { parseField(margin, "-0.01"); }), "must be at least 0, not -0.01");
  EXPECT_EQ(errorOf([&] { parseField(*settingsField("fitness"), "best"); }),
            "must be thesis or weighted, not 'best'");
  // The project file checks the same ranges, naming the key.
  EXPECT_NE(errorOf([] { designRunFromJson(R"({"population": 1})"); })
                .find("design.population: must be a whole number from 2"),
            std::string::npos);
  EXPECT_NE(errorOf([] { designRunFromJson(R"({"path_mode": {"time_step": 0}})"); })
                .find("design.path_mode.time_step: must be above 0"),
            std::string::npos);
  EXPECT_NE(errorOf([] { designRunFromJson(R"({"structure": {"share": 1.5}})"); })
                .find("design.structure.share"),
            std::string::npos);
}

TEST(DesignFields, OverridesTurnTheirSwitches) {
  DesignSettings s;
  applyOverrides(s, {{settingsField("gci.weight"), "0.5"},
                     {settingsField("drives.objective"), "utilisation"},
                     {settingsField("structure.joints_weight"), "2"}});
  EXPECT_TRUE(s.gci.use);
  EXPECT_EQ(s.gci.weight, 0.5);
  EXPECT_TRUE(s.drives.use);
  EXPECT_EQ(s.drives.objective, DriveTerm::Objective::Utilisation);
  EXPECT_TRUE(s.structure.joints);
  EXPECT_EQ(s.structure.jointsWeight, 2.0);
  applyOverrides(s, {{settingsField("gci.weight"), "0"}});
  EXPECT_FALSE(s.gci.use); // a weight of 0 is off
  EXPECT_EQ(errorOf([&] { applyOverrides(s, {{settingsField("population"), "1"}}); }),
            "--population: must be a whole number from 2 to 16777216, not 1");
  EXPECT_EQ(errorOf([&] { applyOverrides(s, {{settingsField("structure.share"), "2"}}); }),
            "structure.share: must be above 0 and at most 1, not 2");
  EXPECT_EQ(s.population, DesignSettings{}.population); // a refused override changes nothing
}

TEST(DesignFields, ANewRunStartsFromTheStoredRunOfItsTemplate) {
  DesignRun stored;
  stored.settings.templateRobot = "arm";
  stored.settings.population = 40;
  stored.settings.seed = 9;
  const std::vector<FieldOverride> seed{{settingsField("seed"), "5"}};
  DesignSettings s = requestedSettings("arm", stored, seed);
  EXPECT_EQ(s.population, 40); // stored
  EXPECT_EQ(s.seed, 5u);       // then the override
  s = requestedSettings("other", stored, seed);
  EXPECT_EQ(s.population, DesignSettings{}.population); // another template's run is not used
  EXPECT_EQ(s.templateRobot, "other");
  DesignSettings base;
  base.population = 7;
  s = requestedSettings("arm", stored, seed, &base);
  EXPECT_EQ(s.population, 7); // the base wins over the stored run
  EXPECT_EQ(s.seed, 5u);
}

TEST(DesignFields, AResumedRunKeepsItsSettings) {
  DesignRun stored;
  stored.settings.population = 12;
  stored.settings.generations = 5;
  EXPECT_NE(errorOf([&] { resumedSettings(stored, 10, {}); }).find("no checkpoint"),
            std::string::npos);
  stored.checkpoint = DesignCheckpoint{};
  const DesignSettings s = resumedSettings(stored, 10, {});
  EXPECT_EQ(s.generations, 10);
  EXPECT_EQ(s.population, 12);
  EXPECT_EQ(errorOf([&] { resumedSettings(stored, 10, {"--seed"}); }),
            "--seed cannot change a resumed run: it keeps its settings");
}

TEST(DesignFields, RunIdsAreStableAndTellRunsApart) {
  DesignSettings s;
  s.templateRobot = "arm";
  const std::string id = designRunId(s);
  EXPECT_EQ(id.size(), 16u);
  EXPECT_EQ(id.rfind("run-", 0), 0u);
  EXPECT_EQ(designRunId(s), id);
  DesignSettings longer = s;
  longer.generations = 500; // a resumed run keeps its id
  EXPECT_EQ(designRunId(longer), id);
  // Any other setting changes it: each field, a parameter, a choice, a criterion's weight.
  const DesignSettings changed = everyFieldChanged();
  std::set<std::string> ids{id};
  for (const SettingsField& f : settingsFields()) {
    if (f.name == "generations") continue;
    DesignSettings t = s;
    f.set(t, f.get(changed));
    if (fieldText(f, t) == fieldText(f, s)) continue;
    EXPECT_TRUE(ids.insert(designRunId(t)).second) << f.name;
  }
  DesignSettings weighted = s;
  weighted.weights[2] = 2.0;
  EXPECT_TRUE(ids.insert(designRunId(weighted)).second);
  DesignSettings chosen = s;
  chosen.choices.push_back({ChoiceKind::Joints, 0, {2.0, 3.0}});
  EXPECT_TRUE(ids.insert(designRunId(chosen)).second);
  // In one project, two runs of the same settings get two ids.
  std::vector<DesignRun> runs(3);
  runs[0].id = id;
  runs[1].id = id + "-2";
  EXPECT_EQ(uniqueRunId(id, runs), id + "-3");
  EXPECT_EQ(uniqueRunId(id, runs, &runs[0]), id); // a run keeps its own id
  EXPECT_EQ(uniqueRunId("run-x", runs), "run-x");
  // The file keeps it; a run read from a file without one gets its settings' id.
  DesignRun r;
  r.settings = s;
  r.id = "run-kept";
  EXPECT_EQ(designRunFromJson(designRunToJson(r)).id, "run-kept");
  EXPECT_EQ(designRunFromJson(R"({"template": "arm"})").id, id);
}

} // namespace
} // namespace ms::test
