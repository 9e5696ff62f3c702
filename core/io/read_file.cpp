#include "io/read_file.hpp"

#include "io/limits.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace ms {

std::string readFileLimited(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    text.append(buffer, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxFileBytes)
      throw std::runtime_error("is larger than " + std::to_string(kMaxFileBytes) +
                               " bytes, the most a file may have");
  }
  if (in.bad()) throw std::runtime_error("cannot be read");
  return text;
}

} // namespace ms
