#pragma once
// The YAML loaders take a path, and their files name others relative to themselves
// (a task: ../robots/ur10e.urdf, ../models/bin.yaml; a scenario: ../tasks/..., ../buses/...;
// a campaign: ../scenarios/...). Once per process, a folder is made with mkdtemp() holding
// a symbolic link to each folder of the source tree's config/ (robots, models, tasks, ...)
// and a folder `fuzz/`; every input is written to fuzz/input.yaml there, so the shipped
// references resolve as they do from config/tasks/. The folder is removed at exit (the
// links only, never what they point to).
#include <unistd.h>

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
    std::string tmpl = (fs::temp_directory_path() / "ramo_fuzz_XXXXXX").string();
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
  std::filesystem::path root_;
  std::string input_;
};

/// The process's sandbox (made on first use, removed at exit).
inline const ConfigSandbox& sandbox() {
  static const ConfigSandbox s;
  return s;
}

}  // namespace ramo::fuzz
