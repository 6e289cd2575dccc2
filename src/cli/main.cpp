#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <malloc.h>
#include <memory>

#include "cli/command.hpp"
#include "cli/options.hpp"
#include "flax/errors.hpp"

namespace flax::cli {

std::vector<Command>& commands() {
  static std::vector<Command> registry;
  return registry;
}

bool register_command(Command command) {
  commands().push_back(std::move(command));
  return true;
}

}  // namespace flax::cli

int main(int argc, char** argv) {
  using flax::ExitCode;
  // A planner call allocates and frees large blocks (grounding tables, search structures, GNN
  // batches of every size). Keep them in the heap instead of mapping and unmapping each one:
  // page faults were a fifth of the time of a 15x15 call and of training.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  CLI::App app{"flax: fast task planning with neuro-symbolic relaxation"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "flax 0.1.0");
  // Before the subcommands are added: they copy it. Usage errors are one line, exit 2.
  app.failure_message(flax::cli::one_line_failure);

  // Registration order depends on link order; sort so that --help is stable.
  auto& registry = flax::cli::commands();
  std::sort(registry.begin(), registry.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  std::vector<std::function<int()>> actions(registry.size());
  std::vector<CLI::App*> subcommands;
  for (size_t i = 0; i < registry.size(); ++i) {
    CLI::App* sub = app.add_subcommand(registry[i].name, registry[i].description);
    actions[i] = registry[i].setup(*sub);
    subcommands.push_back(sub);
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : static_cast<int>(ExitCode::kUsage);
  }

  try {
    for (size_t i = 0; i < subcommands.size(); ++i) {
      if (subcommands[i]->parsed()) return actions[i]();
    }
  } catch (const flax::FlaxError& e) {
    std::fflush(stdout);
    std::cerr << e.what() << "\n";
    return static_cast<int>(e.code());
  } catch (const std::bad_alloc&) {
    std::fflush(stdout);
    std::cerr << "flax: out of memory\n";
    return static_cast<int>(ExitCode::kOutOfMemory);
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::cerr << "flax: internal error: " << e.what() << "\n";
    return static_cast<int>(ExitCode::kInternal);
  }
  return static_cast<int>(ExitCode::kUsage);
}
