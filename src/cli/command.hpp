// The `flax` command's subcommands register themselves here, one file per subcommand, so that
// adding one never touches main.cpp. A subcommand's callback returns the process exit code;
// a FlaxError escaping it is printed as "flax: <message>" and exits with the error's code.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace flax::cli {

struct Command {
  std::string name;
  std::string description;
  // Declares options on `app` and returns the action to run once they are parsed.
  std::function<std::function<int()>(CLI::App& app)> setup;
};

std::vector<Command>& commands();

// Use at namespace scope in a subcommand's file:
//   static const bool registered = flax::cli::register_command({"validate", "...", setup});
bool register_command(Command command);

}  // namespace flax::cli
