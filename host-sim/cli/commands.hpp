#pragma once
/// Sub-commands of the `ramo` host CLI. Each adds itself to the app and sets `run` to
/// the function that executes it. Exit codes of every command: 0 success, 1 the
/// command ran but failed (e.g. a simulation missed its expected outcome), 2 bad input
/// (usage, unreadable or invalid files) with a message on stderr.

#include <CLI/CLI.hpp>
#include <functional>

namespace ramo::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitBadInput = 2;

using Runner = std::function<int()>;

void addFkCommand(CLI::App& app, Runner& run);

}  // namespace ramo::cli
