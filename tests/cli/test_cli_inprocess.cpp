// The CLI's option handling, called in process (ms::cli::run, app/cli_app.hpp): what a verb
// accepts and how it refuses, without spawning the program. The tests that need a process of
// their own (exit on signals, campaign jobs' locks and logs) are in test_cli*.cpp.

#include "cli_app.hpp"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace ms::test {
namespace {

const std::string kPlate = std::string(MS_RESOURCE_DIR) + "/examples/thesis-plate.json";

struct Ran {
  int status = -1;
  std::string out, err;
};

/// ms::cli::run with std::cout and std::cerr captured.
Ran cli(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  std::streambuf* oldOut = std::cout.rdbuf(out.rdbuf());
  std::streambuf* oldErr = std::cerr.rdbuf(err.rdbuf());
  Ran r;
  try {
    r.status = ms::cli::run(args);
  } catch (...) {
    std::cout.rdbuf(oldOut);
    std::cerr.rdbuf(oldErr);
    throw;
  }
  std::cout.rdbuf(oldOut);
  std::cerr.rdbuf(oldErr);
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::string freshPath(const std::string& name) {
  const std::string p = ::testing::TempDir() + "/ms-inprocess-" + name;
  std::filesystem::remove(p);
  return p;
}

TEST(CliInProcess, VersionHelpAndBadCommandLines) {
  Ran r = cli({"--version"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "manipulator-cli " MS_VERSION "\n");
  r = cli({});
  EXPECT_EQ(r.status, 2) << "a verb is required";
  r = cli({"no-such-verb"});
  EXPECT_EQ(r.status, 2);
  r = cli({"indices", kPlate, "--no-such-option"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--no-such-option"), std::string::npos) << r.err;
  r = cli({"design", "--help"});
  EXPECT_EQ(r.status, 0);
  // The lists in the help come from the criteria and algorithms tables.
  EXPECT_NE(r.out.find("CN, KM, FM, MSV, DM, DI, CN_F, 1/CN"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("evonorm (default), nsga2 (Pareto front over QEP and the indices) or "
                       "cmaes (either fitness)"),
            std::string::npos)
      << r.out;
}

TEST(CliInProcess, IndicesJsonNamesEveryCriterion) {
  const Ran r = cli({"indices", kPlate, "--robot", "angular-3dof", "--q", "0.1,0.4,0.7", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* k : {"CN", "KM", "FM", "MSV", "DM", "DI", "CN_F", "1/CN"})
    EXPECT_TRUE(j.at("indices").contains(k)) << k;
  EXPECT_FALSE(j.at("indices").contains("CN_frobenius"));
}

TEST(CliInProcess, AnalyzeChoosesBySolutionOrByAnyCriterion) {
  for (const char* choose : {"best", "first", "closest", "CN", "CN_F", "1/CN"}) {
    const Ran r = cli({"analyze", kPlate, "--robot", "angular-3dof", "--choose", choose, "--json"});
    EXPECT_EQ(r.status, 0) << choose << ": " << r.err;
  }
  const Ran r = cli({"analyze", kPlate, "--robot", "angular-3dof", "--choose", "ICN"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--choose must be best, first, closest or a criterion (CN, KM, FM, MSV, "
                       "DM, DI, CN_F, 1/CN), not 'ICN'"),
            std::string::npos)
      << r.err;
}

TEST(CliInProcess, DesignRefusesWhatItCannotRunAndSaysWhy) {
  const std::string out = freshPath("design.json");
  auto design = [&](std::vector<std::string> extra) {
    std::vector<std::string> args{"design", kPlate, "--robot", "angular-3dof", "-o", out,
                                  "--population", "4", "--generations", "1"};
    args.insert(args.end(), extra.begin(), extra.end());
    return cli(args);
  };
  Ran r = design({"--algorithm", "de"});
  EXPECT_EQ(r.status, 2); // a usage error, found as the command line is read
  EXPECT_NE(r.err.find("--algorithm: must be evonorm, nsga2 or cmaes, not 'de'"), std::string::npos)
      << r.err;
  r = design({"--indices", "CN,XX"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--indices: 'XX' is not a criterion (CN, KM, FM, MSV, DM, DI, CN_F, 1/CN)"),
            std::string::npos)
      << r.err;
  r = design({"--indices", "CN_F:higher"});
  EXPECT_EQ(r.status, 0) << r.err; // any criterion, either direction
  EXPECT_TRUE(std::filesystem::exists(out));
  std::filesystem::remove(out);
  r = design({"--algorithm", "cmaes", "--choose", "alpha2=0,90"});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("CMA-ES has no discrete variables; choose the structure with EvoNorm or "
                       "NSGA-II"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "a refused run writes nothing";
  // A joint range is checked before it is filled value by value.
  for (const char* range : {"joints=1:1e9", "joints=2:13"}) {
    r = design({"--bounds", range});
    EXPECT_EQ(r.status, 1) << range;
    EXPECT_NE(r.err.find("1 <= MIN <= MAX <= 12"), std::string::npos) << r.err;
  }
  r = design({"--bounds", "joints=2:12", "--generations", "1", "--population", "4"});
  EXPECT_EQ(r.err.find("1 <= MIN <= MAX"), std::string::npos) << "12 joints is the edge: " << r.err;
}

TEST(CliInProcess, EveryNumberOptionRefusesNanAndInfinity) {
  const std::string path = std::string(MS_RESOURCE_DIR) + "/examples/thesis-plate-path.json";
  const std::string out = freshPath("never.json");
  const std::vector<std::vector<std::string>> commands{
      {"trajectory", path, "--robot", "0", "--dt"},
      {"trajectory", path, "--robot", "0", "--speed"},
      {"trajectory", path, "--robot", "0", "--acceleration"},
      {"trajectory", path, "--robot", "0", "--max-step"},
      {"size", path, "--robot", "0", "--margin"},
      {"size", path, "--robot", "0", "--dwell"},
      {"workspace", kPlate, "--robot", "0", "--resolution"},
      {"design", kPlate, "--structure", "2..3", "-o", out, "--reach"},
      {"design", kPlate, "--robot", "0", "-o", out, "--path-dt"},
      {"design", kPlate, "--robot", "0", "-o", out, "--gci"},
      {"design", kPlate, "--robot", "0", "-o", out, "--drive-margin"},
  };
  for (const auto& command : commands)
    for (const char* bad : {"nan", "NaN", "inf", "-inf", "1e999"}) {
      std::vector<std::string> args = command;
      args.emplace_back(bad);
      const Ran r = cli(args);
      EXPECT_EQ(r.status, 2) << args[0] << " " << args[args.size() - 2] << " " << bad << ": "
                             << r.err;
      EXPECT_TRUE(r.err.find("finite") != std::string::npos ||
                  r.err.find("expected a number") != std::string::npos)
          << args[args.size() - 2] << " " << bad << ": " << r.err;
    }
  // Seeds are whole numbers within 64 bits: 2^64 is refused, not made 2^64 - 1.
  for (const char* verb : {"analyze", "workspace"}) {
    Ran r = cli({verb, kPlate, "--robot", "0", "--seed", "18446744073709551616"});
    EXPECT_EQ(r.status, 2) << verb << ": " << r.err;
    EXPECT_NE(r.err.find("at most 18446744073709551615"), std::string::npos) << r.err;
    r = cli({verb, kPlate, "--robot", "0", "--seed", "-1"});
    EXPECT_EQ(r.status, 2) << verb << ": " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliInProcess, SlurmScriptValuesAreOnlyWhatSlurmAccepts) {
  // --time and --partition go into #SBATCH lines of a shell script: a newline there would put
  // a command into it. They are refused as the command line is read (before any file).
  const std::string dir = freshPath("no-campaign");
  for (const auto& [option, value] :
       std::vector<std::pair<std::string, std::string>>{{"--time", "01:00:00\nrm -rf ~"},
                                                        {"--time", "1:00; echo"},
                                                        {"--time", "soon"},
                                                        {"--partition", "short\necho x"},
                                                        {"--partition", "a b"},
                                                        {"--partition", "$(id)"}}) {
    const Ran r = cli({"campaign", "slurm", dir, option, value});
    EXPECT_EQ(r.status, 2) << option << " " << value << ": " << r.err;
    EXPECT_NE(r.err.find("must be a"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("\nrm -rf"), std::string::npos) << "shown, not printed: " << r.err;
    EXPECT_EQ(r.err.find("\necho"), std::string::npos) << "shown, not printed: " << r.err;
  }
  // Slurm's own forms pass the check (and the missing folder is the error then).
  for (const char* time : {"30", "30:00", "01:00:00", "2-00", "2-12:30", "2-12:30:00", "UNLIMITED"}) {
    const Ran r = cli({"campaign", "slurm", dir, "--time", time, "--partition", "gpu,short.v2"});
    EXPECT_EQ(r.status, 1) << time << ": " << r.err;
  }
}

TEST(CliInProcess, StructureFreeDesignChecksItsRangeAndTwists) {
  const std::string out = freshPath("structure.json");
  auto structure = [&](const std::string& range, const std::string& twists) {
    return cli({"design", kPlate, "--structure", range, "--twists", twists, "-o", out,
                "--population", "8", "--generations", "1", "--fitness", "weighted"});
  };
  Ran r = structure("5..3", "0,90");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--structure 5..3: expected 1 <= MIN <= MAX"), std::string::npos) << r.err;
  r = structure("three", "0,90");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--structure three: expected MIN..MAX joints, e.g. 3..6"), std::string::npos)
      << r.err;
  r = structure("2..3", "0, ninety");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--twists: the twist 'ninety' is not a number of degrees or \"free\""),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = structure("3..4", "0, 90, FREE");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out));
  std::filesystem::remove(out);
}

} // namespace
} // namespace ms::test
