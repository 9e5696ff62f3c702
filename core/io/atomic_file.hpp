#pragma once
/// \file
/// Atomic file writing: a temporary file in the target's folder, flushed to disk, then renamed
/// over the target, so that a reader (or a crash) sees either the old or the new complete file.

#include <filesystem>
#include <string>

namespace ms {

/// Writes text to `file` atomically; on any failure the previous file is left untouched, the
/// temporary is removed and std::runtime_error says which step failed.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text);

} // namespace ms
