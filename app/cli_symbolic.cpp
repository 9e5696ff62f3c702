#include "cli_symbolic.hpp"

#include "cli_common.hpp"

#include "io/atomic_file.hpp"
#include "io/project_file.hpp"
#include "symbolic/export.hpp"
#include "symbolic/symbolic_model.hpp"

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <unistd.h>

namespace ms::cli {
namespace {

struct SymbolicOptions {
  std::string project;
  std::string robot;
  std::string what;
  std::string format = "text";
  std::string out;
  std::string function;
  bool symbolicConstants = false;
  bool overwrite = false;
  bool timing = false;
  double timeLimit = 120.0; // seconds; 0: none
};

std::atomic<bool> g_cancel{false};
std::atomic<int> g_signal{0};

extern "C" void onSymbolicSignal(int sig) {
  g_signal = sig;
  g_cancel = true; // an atomic store: safe in a signal handler
}

void runSymbolic(const SymbolicOptions& o) {
  // Check the words before the (possibly long) generation.
  const symbolic::Quantity what = symbolic::quantityFromName(o.what);
  const symbolic::Format format = symbolic::formatFromName(o.format);
  if (!o.function.empty()) symbolic::requireCIdentifier(o.function);
  if (!o.out.empty()) requireOutput(o.out, o.overwrite);
  const Project project = loadProject(o.project);
  const Robot* robot = &chooseRobot(project, o.robot, o.project);
  symbolic::Options options;
  options.symbolicConstants = o.symbolicConstants;
  // Ctrl-C, SIGTERM and SIGHUP cancel the generation; so does the time limit.
  options.cancel = &g_cancel;
  for (int sig : {SIGINT, SIGTERM, SIGHUP})
    std::signal(sig, onSymbolicSignal);
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  options.progress = [tty](double fraction, const std::string& step) {
    if (tty) std::fprintf(stderr, "\r%3.0f %%  %-50.50s", 100.0 * fraction, step.c_str());
  };
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  const auto start = std::chrono::steady_clock::now();
  // The watchdog: the time limit cancels the generation; and a signal ends the program within
  // a second even when GiNaC is inside one long operation that does not look at the flag
  // (nothing has been written: the output is written whole at the end).
  std::thread watchdog([&] {
    using Clock = std::chrono::steady_clock;
    std::optional<Clock::time_point> signalled;
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      const auto now = Clock::now();
      if (o.timeLimit > 0 && now - start >= std::chrono::duration<double>(o.timeLimit))
        g_cancel = true;
      if (g_signal && !signalled) signalled = now;
      if (signalled && now - *signalled >= std::chrono::seconds(1)) {
        const double seconds = std::chrono::duration<double>(now - start).count();
        std::fprintf(stderr, "%smanipulator-cli: error: cancelled after %.1f s; nothing was written\n",
                     tty ? "\r" : "", seconds);
        std::_Exit(1);
      }
    }
  });
  auto stopWatchdog = [&] {
    {
      std::lock_guard<std::mutex> lock(mutex);
      done = true;
    }
    finished.notify_all();
    if (watchdog.joinable()) watchdog.join();
    for (int sig : {SIGINT, SIGTERM, SIGHUP})
      std::signal(sig, SIG_DFL);
    if (tty) std::fprintf(stderr, "\r%60s\r", "");
  };
  std::optional<symbolic::Model> generated;
  try {
    generated = symbolic::generate(*robot, what, options);
  } catch (const symbolic::Cancelled&) {
    stopWatchdog();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char when[32];
    std::snprintf(when, sizeof when, "%.1f", seconds);
    throw std::runtime_error(
        std::string(g_signal ? "cancelled" : "stopped at the time limit") + " after " + when +
        " s; nothing was written" +
        (g_signal ? "" : " (raise --time-limit; a model of fewer joints is much smaller)"));
  } catch (...) {
    stopWatchdog();
    throw;
  }
  stopWatchdog();
  const symbolic::Model& model = *generated;
  const std::string text = symbolic::exportModel(model, format, o.function);
  if (o.timing)
    std::cerr << "generated " << symbolic::quantityName(what) << " of '" << robot->name << "' in "
              << model.seconds << " s (" << model.terms() << " terms)\n";
  if (o.out.empty()) {
    std::cout << text;
  } else {
    writeFileAtomically(o.out, text, outputMode(o.overwrite));
    std::cerr << "wrote " << o.out << '\n';
  }
}

} // namespace

void addSymbolicCommand(CLI::App& app) {
  auto o = std::make_shared<SymbolicOptions>();
  CLI::App* cmd = app.add_subcommand(
      "symbolic", "symbolic model (GiNaC): FK, Jacobian, M, G or Newton-Euler tau as LaTeX, C "
                  "or text");
  cmd->add_option("project", o->project, "project file (JSON)")->required();
  cmd->add_option("--robot", o->robot,
                  "robot name or 0-based index (needed when the project has several)");
  cmd->add_option("--what", o->what, "fk, jacobian, mass, gravity or tau")->required();
  cmd->add_option("--format", o->format, "latex, c or text (default)");
  cmd->add_flag("--symbolic-constants", o->symbolicConstants,
                "keep the non-zero DH constants and link masses as symbols");
  cmd->add_option("--function", o->function, "name of the C function (default ms_ROBOT_WHAT)");
  cmd->add_option("-o,--out", o->out, "write to this file (atomically) instead of stdout");
  cmd->add_flag("--force", o->overwrite, "replace the --out file if it exists");
  cmd->add_flag("--time", o->timing, "print the generation time and size on stderr");
  cmd->add_option("--time-limit", o->timeLimit,
                  "stop the generation after this many seconds (default 120; 0: no limit); "
                  "Ctrl-C cancels it too")
      ->check(kNonNegative)
      ->check(CLI::Range(0.0, 1e7));
  cmd->callback(verb([o] {
    runSymbolic(*o);
    return 0;
  }));
}

} // namespace ms::cli
