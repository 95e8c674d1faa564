#pragma once
// The YAML loaders take a path, and their files name others relative to themselves
// (a task: ../robots/ur10e.urdf, ../models/bin.yaml; a scenario: ../tasks/..., ../buses/...;
// a campaign: ../scenarios/...). Once per process, a folder is made with mkdtemp() holding
// a symbolic link to each folder of the source tree's config/ (robots, models, tasks, ...)
// and a folder `fuzz/`; every input is written to fuzz/input.yaml there, so the shipped
// references resolve as they do from config/tasks/. The folder is removed at exit (the
// links only, never what they point to). A process that crashes, times out or is killed
// leaves its folder (no destructors run; nine were left by the first campaign), so each new
// sandbox also removes the ramo_fuzz_<pid>_* folders of processes that are gone.
#include <signal.h>
#include <unistd.h>

#include <cerrno>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#ifndef RAMO_CONFIG_DIR
#error "RAMO_CONFIG_DIR (the source tree's config/) must be defined"
#endif

namespace ramo::fuzz {

class ConfigSandbox {
 public:
  ConfigSandbox() {
    namespace fs = std::filesystem;
    removeStale(fs::temp_directory_path());
    std::string tmpl = (fs::temp_directory_path() / ("ramo_fuzz_" + std::to_string(::getpid()) + "_XXXXXX")).string();
    if (mkdtemp(tmpl.data()) == nullptr) std::abort();
    root_ = tmpl;
    for (const auto& e : fs::directory_iterator(RAMO_CONFIG_DIR)) {
      if (e.is_directory()) fs::create_directory_symlink(e.path(), root_ / e.path().filename());
    }
    fs::create_directory(root_ / "fuzz");
    input_ = (root_ / "fuzz" / "input.yaml").string();
  }
  ~ConfigSandbox() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);  // does not follow the links
  }
  ConfigSandbox(const ConfigSandbox&) = delete;
  ConfigSandbox& operator=(const ConfigSandbox&) = delete;

  /// Writes the bytes to fuzz/input.yaml (replacing the last input) and returns its path.
  const std::string& write(const std::uint8_t* data, std::size_t size) const {
    std::FILE* f = std::fopen(input_.c_str(), "wb");
    if (f == nullptr) std::abort();
    if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
    if (std::fclose(f) != 0) std::abort();
    return input_;
  }

 private:
  // ramo_fuzz_<pid>_XXXXXX with a fuzz/ folder, of a pid that no longer exists.
  static void removeStale(const std::filesystem::path& tmp) {
    namespace fs = std::filesystem;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(tmp, ec)) {
      const std::string n = e.path().filename().string();
      if (n.rfind("ramo_fuzz_", 0) != 0 || !fs::is_directory(e.path() / "fuzz", ec)) continue;
      const long pid = std::strtol(n.c_str() + 10, nullptr, 10);
      if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)) fs::remove_all(e.path(), ec);
    }
  }

  std::filesystem::path root_;
  std::string input_;
};

/// The process's sandbox (made on first use, removed at exit).
inline const ConfigSandbox& sandbox() {
  static const ConfigSandbox s;
  return s;
}

}  // namespace ramo::fuzz
