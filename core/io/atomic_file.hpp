#pragma once
/// \file
/// Atomic file writing: a temporary file in the target's folder, flushed to disk, then renamed
/// over the target, so that a reader (or a crash, a kill or a full disk) sees either the old or
/// the new complete file, never a part.
///
/// - The temporary is named `<name>.partial-<pid>-XXXXXX` beside the target, so that one left by a
///   killed process is visible; each write removes those of processes that no longer run.
/// - WriteMode::Replace keeps an existing target's permission bits; a new file gets 0666 less
///   the umask, as any program's would.
/// - WriteMode::NoReplace refuses an existing target, atomically: when two processes write the
///   same new file, exactly one succeeds and the other gets FileExistsError.

#include <filesystem>
#include <stdexcept>
#include <string>

namespace ms {

enum class WriteMode { Replace, NoReplace };

/// The target exists and the write was not allowed to replace it.
class FileExistsError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Writes text to `file` atomically; on any failure the previous file is left untouched, the
/// temporary is removed and std::runtime_error says which step failed (FileExistsError for
/// NoReplace on an existing file).
void writeFileAtomically(const std::filesystem::path& file, const std::string& text,
                         WriteMode mode = WriteMode::Replace);

/// Throws std::runtime_error unless a file can be created in the folder `file` would go into
/// (it exists, is a folder and is writable): the check a long run makes before it starts.
void requireWritableFolder(const std::filesystem::path& file);

} // namespace ms
