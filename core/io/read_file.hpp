#pragma once
/// \file
/// Reading a whole input file with the size limit every reader enforces (io/limits.hpp).

#include <filesystem>
#include <string>

namespace ms {

/// The bytes of `file`, refusing more than kMaxFileBytes (also from a pipe or device, which are
/// read only up to the limit). Throws std::runtime_error whose message says why, without the
/// file's name (the caller's error type adds it): "cannot open: ...", "is larger than ...".
std::string readFileLimited(const std::filesystem::path& file);

} // namespace ms
