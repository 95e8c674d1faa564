#include "ramo/config/file_check.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "ramo/config/error.hpp"

namespace ramo::config {
namespace {

constexpr const char* kMissing = "does not exist";

std::string kindProblem(const struct stat& st) {
  if (S_ISREG(st.st_mode)) return "";
  if (S_ISDIR(st.st_mode)) return "is a directory, not a file";
  if (S_ISFIFO(st.st_mode)) return "is a FIFO (named pipe), not a regular file";
  if (S_ISCHR(st.st_mode)) return "is a character device, not a regular file";
  if (S_ISBLK(st.st_mode)) return "is a block device, not a regular file";
  if (S_ISSOCK(st.st_mode)) return "is a socket, not a regular file";
  return "is not a regular file";
}

std::string errnoProblem(int e) {
  switch (e) {
    case ENOENT: return kMissing;
    case ELOOP: return "is a symbolic link loop (too many levels of symbolic links)";
    case EACCES: return "permission denied";
    case ENOTDIR: return "a component of the path is not a directory";
    case ENAMETOOLONG: return "the path is too long";
    default: return std::strerror(e);
  }
}

}  // namespace

std::string inputFileProblem(const std::string& path) {
  if (path.empty()) return "no file name given";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return errnoProblem(errno);
  if (std::string k = kindProblem(st); !k.empty()) return k;
  if (::access(path.c_str(), R_OK) != 0) return errnoProblem(errno);
  return "";
}

void requireInputFile(const std::string& path, const std::string& what) {
  const std::string p = inputFileProblem(path);
  if (p == kMissing) throw ConfigError(path, 0, "cannot open " + what);  // the loaders' wording since issue 3
  if (!p.empty()) throw ConfigError(path, 0, what + ": " + p);
}

std::string readInputFile(const std::string& path, const std::string& what) {
  requireInputFile(path, what);
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw ConfigError(path, 0, what + ": cannot open: " + errnoProblem(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw ConfigError(path, 0, what + ": " + kindProblem(st));
  }
  std::string out;
  out.reserve(static_cast<std::size_t>(st.st_size));
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      throw ConfigError(path, 0, what + ": read error: " + std::strerror(e));
    }
    out.append(buf, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return out;
}

bool sameFile(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

std::string outputFileProblem(const std::string& path, const std::vector<std::string>& inputs) {
  if (path.empty()) return "no file name given";
  namespace fs = std::filesystem;
  const fs::path norm = fs::absolute(fs::path(path)).lexically_normal();
  for (const std::string& in : inputs) {
    if (sameFile(path, in) || fs::absolute(fs::path(in)).lexically_normal() == norm) {
      return "is also an input (" + in + "): writing it would destroy that input";
    }
  }
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    if (std::string k = kindProblem(st); !k.empty()) return k + " (refusing to write over it)";
    struct stat lst {};
    if (::lstat(path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode)) {
      return "is a symbolic link (writing replaces the link, not its target; name the target)";
    }
    return "";
  }
  if (errno == ELOOP) return errnoProblem(ELOOP);
  const fs::path dir = norm.parent_path();
  struct stat ds {};
  if (::stat(dir.c_str(), &ds) != 0) return "its folder " + dir.string() + " " + errnoProblem(errno);
  if (!S_ISDIR(ds.st_mode)) return "its folder " + dir.string() + " is not a directory";
  return "";
}

void requireOutputFile(const std::string& path, const std::string& what, const std::vector<std::string>& inputs) {
  if (const std::string p = outputFileProblem(path, inputs); !p.empty()) throw ConfigError(path, 0, what + ": " + p);
}

}  // namespace ramo::config
