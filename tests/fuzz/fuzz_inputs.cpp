// libFuzzer target for three more readers of untrusted input, chosen by the first byte:
//   'c' a campaign file (its relative paths resolve in MS_FUZZ_FOLDER, which holds the plate
//       project as thesis-plate.json),
//   'd' a drive catalogue,
//   'p' a project whose task has a timed path, planned for its first robot.
// Any input must give a result or the reader's documented refusal (ProjectError,
// ValidationError, std::invalid_argument for a path that cannot be planned), never a crash, a
// hang or another exception; a catalogue that reads must write and read back to the same text.
// Built and run by scripts/fuzz.sh.

#include "io/campaign_file.hpp"
#include "io/drive_catalogue.hpp"
#include "io/project_file.hpp"
#include "model/validation.hpp"
#include "search/run_control.hpp"
#include "trajectory/trajectory.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

namespace {

/// Raises `flag` after `seconds` unless stopped first: a long but legal plan (a million samples)
/// is cancelled instead of taken for a hang.
class Deadline {
public:
  Deadline(std::atomic<bool>& flag, double seconds)
      : m_thread([this, &flag, seconds] {
          std::unique_lock<std::mutex> lock(m_mutex);
          if (!m_done.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return m_stop; }))
            flag = true;
        }) {}
  ~Deadline() {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_stop = true;
    }
    m_done.notify_one();
    m_thread.join();
  }

private:
  std::mutex m_mutex;
  std::condition_variable m_done;
  bool m_stop = false;
  std::thread m_thread;
};

void campaign(const std::string& text) {
  // A campaign may name any file; devices and the process' own files are no parser's question.
  for (const char* outside : {"/dev", "/proc", "/sys"})
    if (text.find(outside) != std::string::npos) return;
  const char* folder = std::getenv("MS_FUZZ_FOLDER");
  try {
    const ms::CampaignPlan plan = ms::parseCampaign(text, folder ? folder : ".", "fuzz");
    const std::string manifest = ms::manifestToJson(plan);
    if (ms::manifestToJson(ms::manifestFromJson(manifest, "manifest")) != manifest) __builtin_trap();
  } catch (const ms::ProjectError&) {
  }
}

void catalogue(const std::string& text) {
  try {
    const ms::DriveCatalogue c = ms::parseDriveCatalogue(text, "fuzz");
    const std::string written = ms::serializeDriveCatalogue(c);
    if (ms::serializeDriveCatalogue(ms::parseDriveCatalogue(written, "re-read")) != written)
      __builtin_trap();
  } catch (const ms::ProjectError&) {
  }
}

void timedPath(const std::string& text) {
  ms::Project project;
  try {
    project = ms::parseProject(text, "fuzz");
  } catch (const ms::ProjectError&) {
    return;
  }
  if (project.robots.empty() || !project.task.path) return;
  std::atomic<bool> cancel{false};
  ms::TrajectoryOptions o;
  o.timeStep = 0.02;
  o.cancel = &cancel;
  try {
    const Deadline deadline(cancel, 2.0);
    const ms::TrajectoryResult r = ms::planTrajectory(project.robots.front(), project.task, o);
    if (!r.samples.empty() && !(r.duration >= 0.0)) __builtin_trap(); // a NaN or negative time
  } catch (const ms::ValidationError&) {
  } catch (const ms::Cancelled&) {
  } catch (const std::invalid_argument&) {
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0]) {
  case 'c': campaign(text); break;
  case 'd': catalogue(text); break;
  case 'p': timedPath(text); break;
  default: break;
  }
  return 0;
}
