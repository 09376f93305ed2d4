// Writing result files so that a failure never leaves a half-written file behind.
#pragma once

#include <optional>
#include <string>

namespace primseg::cli {

/// Writes `bytes` to `path` by writing `path`.tmp and renaming it over `path` (atomic on POSIX
/// within one file system). Returns a one-line problem naming the file on failure; the
/// temporary file is removed then.
std::optional<std::string> writeFileAtomically(const std::string& path, const std::string& bytes);

/// A problem that would stop `outputPath` from being written later (its directory is missing
/// or it is a directory), checked before the slow work starts; nothing when it looks writable.
std::optional<std::string> checkOutputPath(const std::string& outputPath);

/// True when both paths name the same file (after resolving ".", "..", symlinks; for a file that
/// exists, by device and inode).
bool isSameFile(const std::string& first, const std::string& second);

}  // namespace primseg::cli
