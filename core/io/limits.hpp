#pragma once
/// \file
/// The limits every file reader enforces, each with a message that says which was passed and
/// where (docs/files.md lists them). They keep hostile or broken input from exhausting memory,
/// the stack or time; real projects stay far below them.

#include <cstddef>

namespace ms {

/// Largest project, checkpoint or URDF file read [bytes]: 64 MiB. (The bundled design projects,
/// with their histories and checkpoints, are under 0.5 MB.)
inline constexpr std::size_t kMaxFileBytes = std::size_t{64} << 20;
/// Deepest nesting of JSON arrays and objects (a project needs 6) and of XML elements (a URDF
/// needs 5).
inline constexpr int kMaxNestingDepth = 100;

} // namespace ms
