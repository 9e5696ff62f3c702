#pragma once
// What the verbs of manipulator-cli share: their options, how a verb runs inside CLI11's parse,
// number lists on the command line, and loading the project and its robot.

#include "io/atomic_file.hpp"
#include "io/project_file.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ms::cli {

inline constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// The options of the model, analysis and design verbs (each verb reads its own).
struct Options {
  std::string project;
  std::string robot;
  std::string q, qd, qdd, wrench;
  std::string rows;
  std::string length = "auto";
  std::string robots;          // compare: comma-separated names or indices
  std::string format = "text"; // analyze, compare
  std::string choose = "best"; // analyze, compare
  std::string method = "lm";   // analyze, compare
  bool numericIk = false;      // analyze, compare: no closed-form IK
  std::string out;             // compare: output file
  int restarts = 24;
  std::uint64_t seed = 1;
  // design: the settings fields' option texts and flags, by field name (design/design_fields.hpp)
  std::map<std::string, std::string> designFields;
  std::map<std::string, bool> designFlags;
  int threads = 0;
  bool jsonLines = false;
  bool degrees = false;
  bool asJson = false;
  bool overwrite = false;
  bool resume = false;
  std::string free, bounds, indices; // design: design space and index set
  std::string structure;              // design: --structure MIN..MAX (structure-free design)
  double reach = 0.0;                 // design: --reach M of the generic arm (0: from the task)
  std::string twists = "0,90,-90";    // design: --twists DEGREES (structure-free design)
  bool revoluteOnly = false;          // design: --revolute-only (no type choices)
  std::vector<std::string> choices;   // design: --choose NAME=V1,V2,... (choices on a template)
  std::string structuresOut;          // design: --structures FILE (the structure table)
  bool driveGenes = false;            // design: --drive-genes (drive choices as genes)
  const CLI::App* designCommand = nullptr; // design: to tell given options from defaults
};

/// The one way a verb runs: as its subcommand's callback, inside app.parse(). `run` returns the
/// exit status (0, or 3 when analyze finds unreached waypoints). A verb's error (any
/// std::exception) is printed as "manipulator-cli: error: ..." and leaves app.parse() as
/// CLI::RuntimeError (exit status 1); a status other than 0 leaves it as CLI::RuntimeError with
/// that status, and 0 as CLI::Success, so that main's `catch (const CLI::ParseError&)` with
/// app.exit() ends the program either way.
std::function<void()> verb(std::function<int()> run);

/// A check for unsigned options (seeds): a whole number from 0 to 2^64 - 1. CLI11 would wrap
/// "-1" round to 2^64 - 1 and make 2^64 and beyond 2^64 - 1.
CLI::Validator unsignedNumber();
inline const CLI::Validator kNotNegative = unsignedNumber();

/// Number checks for every real option: CLI11's PositiveNumber and NonNegativeNumber let "nan"
/// through (NaN compares false both ways), and an infinity is no setting either. A usage error
/// (exit status 2) names what is wrong: "must be a finite number, not nan".
/// `zeroAllowed`: at least 0, else above 0.
CLI::Validator finiteNumber(bool zeroAllowed, const char* name);
inline const CLI::Validator kPositive = finiteNumber(false, "POSITIVE");
inline const CLI::Validator kNonNegative = finiteNumber(true, "NON-NEGATIVE");

/// --rows: "position", "pose" or a list of x, y, z, roll, pitch, yaw.
ComponentMask parseRows(const std::string& text);
/// Comma-separated finite numbers; `option` names the option in errors.
std::vector<double> parseList(const std::string& text, const char* option);
/// Comma-separated words, empty ones dropped.
std::vector<std::string> splitList(const std::string& text);
/// A joint-space vector from the command line: one value per joint, revolute values in degrees
/// when `degrees`; zeros when `text` is empty.
Eigen::VectorXd jointValues(const Robot& robot, const std::string& text, const char* option,
                            bool degrees);

/// Before a verb does its work: -o OUT must be new unless `force`, and its folder must exist and
/// be writable (so that a long run does not find out at its end).
void requireOutput(const std::string& out, bool force);
/// How a verb writes -o OUT: never over an existing file without --force, even when another
/// process creates it meanwhile.
inline WriteMode outputMode(bool force) {
  return force ? WriteMode::Replace : WriteMode::NoReplace;
}

/// The robot `nameOrIndex` of the project read from `file`, or its only robot when empty.
const Robot& chooseRobot(const Project& project, const std::string& nameOrIndex,
                         const std::string& file);

struct Loaded {
  Project project;
  const Robot* robot = nullptr;
};
/// The project of o.project and the robot of o.robot (chooseRobot()).
Loaded load(const Options& o);
/// Throws unless the project has task waypoints.
void requireTask(const Loaded& l, const Options& o);

/// The first keys of every verb's JSON document: verb, robot, dof.
nlohmann::json header(const Robot& r, const char* verb);

/// PROJECT, --robot, --json and (where the verb reads them) --q and --deg: the options of every
/// verb on one robot.
/// `jointValues`: --q and --deg too (fk, jacobian, dynamics, indices, analyze's first start).
void addCommonOptions(CLI::App* cmd, Options& o, bool jointValues = true);

/// "robot 'name': 3 joints (RRR), standard DH".
std::string describe(const Robot& r);

/// The subcommands of each verb group, added to `app` with `o` as their options.
void addModelCommands(CLI::App& app, Options& o);    // fk, jacobian, dynamics, indices
void addAnalysisCommands(CLI::App& app, Options& o); // analyze, compare
void addDesignCommand(CLI::App& app, Options& o);    // design
void addWorkspaceCommand(CLI::App& app, Options& o); // workspace
void addTrajectoryCommand(CLI::App& app, Options& o); // trajectory
void addSizeCommand(CLI::App& app, Options& o);       // size
void addCampaignCommands(CLI::App& app);              // campaign plan|run|job|slurm|status|merge|verify

} // namespace ms::cli
