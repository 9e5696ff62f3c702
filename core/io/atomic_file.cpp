#include "io/atomic_file.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

namespace ms {
namespace {

std::filesystem::path folderOf(const std::filesystem::path& file) {
  return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

/// The process's umask, read without changing it (umask() would change it for every thread).
mode_t currentUmask() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
  return 022;
}

/// Removes `<name>.partial-<pid>-*` temporaries of processes that no longer run.
void removeStaleTemporaries(const std::filesystem::path& dir, const std::string& name) {
  const std::string prefix = name + ".partial-";
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string f = entry.path().filename().string();
    if (f.rfind(prefix, 0) != 0) continue;
    const std::string rest = f.substr(prefix.size());
    const auto dash = rest.find('-');
    if (dash == std::string::npos || dash == 0) continue;
    long pid = 0;
    try {
      pid = std::stol(rest.substr(0, dash));
    } catch (const std::exception&) {
      continue;
    }
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      std::filesystem::remove(entry.path(), ec);
  }
}

} // namespace

void writeFileAtomically(const std::filesystem::path& file, const std::string& text,
                         WriteMode mode) {
  const std::filesystem::path dir = folderOf(file);
  const std::string name = file.filename().string();
  if (mode == WriteMode::NoReplace && std::filesystem::exists(file))
    throw FileExistsError(file.string() + " exists; pass --force to replace it");
  removeStaleTemporaries(dir, name);
  std::string pattern =
      (dir / (name + ".partial-" + std::to_string(::getpid()) + "-XXXXXX")).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0)
    throw std::runtime_error(file.string() + ": cannot create a temporary file in " + dir.string() +
                             ": " + std::strerror(errno));
  auto failWith = [&](const char* step) {
    const int err = errno;
    ::close(fd);
    ::unlink(pattern.c_str());
    throw std::runtime_error(file.string() + ": " + step + " failed: " + std::strerror(err) +
                             "; the previous file is unchanged");
  };
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t k = ::write(fd, text.data() + written, text.size() - written);
    if (k < 0) {
      if (errno == EINTR) continue;
      failWith("writing");
    }
    written += static_cast<std::size_t>(k);
  }
  // An existing file keeps its permissions (a private 0600 file stays private).
  struct stat existing {};
  const mode_t permissions = ::stat(file.c_str(), &existing) == 0
                                 ? static_cast<mode_t>(existing.st_mode & 07777)
                                 : static_cast<mode_t>(0666 & ~currentUmask());
  if (::fchmod(fd, permissions) != 0) failWith("setting permissions");
  if (::fsync(fd) != 0) failWith("flushing to disk");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(pattern.c_str());
    throw std::runtime_error(file.string() + ": closing failed: " + std::strerror(err));
  }
  if (mode == WriteMode::NoReplace) {
    // link() fails when the target exists, atomically: of two writers, one wins.
    const int linked = ::link(pattern.c_str(), file.c_str());
    const int err = errno;
    ::unlink(pattern.c_str());
    if (linked != 0) {
      if (err == EEXIST)
        throw FileExistsError(file.string() +
                              " exists (another program wrote it meanwhile); pass --force to "
                              "replace it");
      throw std::runtime_error(file.string() + ": creating the file failed: " +
                               std::strerror(err));
    }
    return;
  }
  if (std::rename(pattern.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(pattern.c_str());
    throw std::runtime_error(file.string() + ": renaming the temporary file failed: " +
                             std::strerror(err) + "; the previous file is unchanged");
  }
}

void requireWritableFolder(const std::filesystem::path& file) {
  const std::filesystem::path dir = folderOf(file);
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw std::runtime_error(file.string() + ": the folder " + dir.string() + " does not exist");
  std::string probe = (dir / (file.filename().string() + ".partial-" +
                              std::to_string(::getpid()) + "-XXXXXX"))
                          .string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0)
    throw std::runtime_error(file.string() + ": cannot write into " + dir.string() + ": " +
                             std::strerror(errno));
  ::close(fd);
  ::unlink(probe.c_str());
}

} // namespace ms
