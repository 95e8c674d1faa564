#pragma once
/// The one check of every file a loader or command reads or writes (docs/task-format.md,
/// "Files"): inputs must be regular files, outputs regular files or absent, and never an
/// input. Inspected with stat() and opened with O_NONBLOCK, so a FIFO without a writer is
/// refused at once instead of blocking start-up, and a device is never read or replaced.

#include <string>
#include <vector>

namespace ramo::config {

/// Why `path` cannot be read as an input ("is a directory", "is a FIFO (named pipe)",
/// "is a character device", "does not exist", "symbolic link loop", ...); empty when it is
/// a regular file (symbolic links followed) that this process may read.
[[nodiscard]] std::string inputFileProblem(const std::string& path);

/// Throws ConfigError(path, 0, "<what>: <problem>") when inputFileProblem(path) is not empty.
void requireInputFile(const std::string& path, const std::string& what);

/// The whole content of a regular file: requireInputFile, then open(O_NONBLOCK) and fstat
/// again (the path cannot be swapped for a FIFO in between), then read. ConfigError on any
/// failure, with `what` ("task file", "bus file", ...).
[[nodiscard]] std::string readInputFile(const std::string& path, const std::string& what);

/// Why `path` cannot be written as an output: it exists and is not a regular file (a
/// directory, a device such as /dev/full, a FIFO), its folder does not exist, or it is the
/// same file as one of `inputs` (same device and inode, or the same normalised path).
/// Empty when it may be written (created, or replaced by rename).
[[nodiscard]] std::string outputFileProblem(const std::string& path, const std::vector<std::string>& inputs = {});

/// Throws ConfigError(path, 0, "<what>: <problem>") when outputFileProblem is not empty.
void requireOutputFile(const std::string& path, const std::string& what, const std::vector<std::string>& inputs = {});

/// True when `a` and `b` name the same existing file (st_dev and st_ino, links followed).
[[nodiscard]] bool sameFile(const std::string& a, const std::string& b);

}  // namespace ramo::config
