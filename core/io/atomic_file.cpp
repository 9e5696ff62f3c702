#include "io/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace ms {

void writeFileAtomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  std::string pattern = (dir / ("." + file.filename().string() + ".XXXXXX")).string();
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
  if (::fchmod(fd, 0644) != 0) failWith("setting permissions");
  if (::fsync(fd) != 0) failWith("flushing to disk");
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(pattern.c_str());
    throw std::runtime_error(file.string() + ": closing failed: " + std::strerror(err));
  }
  if (std::rename(pattern.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(pattern.c_str());
    throw std::runtime_error(file.string() + ": renaming the temporary file failed: " +
                             std::strerror(err) + "; the previous file is unchanged");
  }
}

} // namespace ms
