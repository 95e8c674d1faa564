#pragma once
/// Sub-commands of the `ramo` host CLI. Each cmd_*.cpp defines one command and registers
/// it with a file-scope `CommandRegistrar`; main() adds every registered command.
///
/// Exit codes of every command: 0 success; 1 the command ran but its result is a
/// failure (e.g. a simulation missed its expected outcome); 2 bad input (usage,
/// unreadable or invalid files), with a message on stderr.

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace ramo::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

/// What a parsed sub-command runs; set by the command's callback.
using Runner = std::function<int()>;
/// Adds a sub-command to `app`; its CLI11 callback must assign `run`.
using CommandFactory = void (*)(CLI::App& app, Runner& run);

inline std::vector<CommandFactory>& commandRegistry() {
  static std::vector<CommandFactory> r;
  return r;
}

struct CommandRegistrar {
  explicit CommandRegistrar(CommandFactory f) { commandRegistry().push_back(f); }
};

}  // namespace ramo::cli
