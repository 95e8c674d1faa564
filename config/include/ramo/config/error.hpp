#pragma once
/// Start-up errors: every loader throws ConfigError with the file, the line (0 when
/// unknown) and what was expected. Only start-up code throws; the cycle never does.

#include <stdexcept>
#include <string>

namespace ramo::config {

class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, int line, const std::string& what)
      : std::runtime_error(format(file, line, what)), file_(std::move(file)), line_(line) {}

  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& what) {
    return line > 0 ? file + ":" + std::to_string(line) + ": " + what : file + ": " + what;
  }
  std::string file_;
  int line_;
};

}  // namespace ramo::config
