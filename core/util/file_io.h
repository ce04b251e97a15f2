#pragma once
/// @file
/// Bounded, non-blocking reading of input files and atomic writing of output files, shared by
/// every reader of a user-supplied path (URDF, frames, state, spec, nominal, plan) and every
/// writer of a result (plans, postures).

#include <cstddef>
#include <string>

namespace wbp {

/// Default upper bound on the size of an input file (64 MiB; models, specs and states are far
/// smaller, plans have their own limit in PlanReadOptions).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

/// Reads the whole of `path`, which must be a regular file of at most `max_bytes` bytes; `what`
/// names the expected content in errors ("URDF file", "state file"). A FIFO, socket, device
/// (/dev/zero) or directory is refused at once, without blocking or reading it.
/// @throws std::runtime_error "<path>: <problem>; expected a <what>" on any failure.
std::string ReadInputFile(const std::string& path, const std::string& what,
                          std::size_t max_bytes = kMaxInputFileBytes);

/// Throws unless `path` names a regular file (checked without opening it), with the message of
/// ReadInputFile. For readers that hand the path to a library (meshes, plugins) and for
/// checking a path before a long computation.
void RequireRegularFile(const std::string& path, const std::string& what);

/// Writes `text` to `path` atomically: into a temporary file in the same folder, flushed and
/// closed, then renamed over `path`. A crash or interruption leaves either the old file or the
/// complete new one (and possibly a stray "<path>.tmp-*" file), never a truncated `path`.
/// @throws std::runtime_error naming `path` and `what` ("plan file", "posture file").
void WriteFileAtomically(const std::string& path, const std::string& text, const std::string& what);

}  // namespace wbp
