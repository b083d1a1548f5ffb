#include "commands.hpp"

#include <exception>
#include <iostream>

namespace loong::cli {

void register_all(CLI::App& app, CommandList& commands) {
  register_generate(app, commands);
  register_demo(app, commands);
  register_corridor(app, commands);
  register_plan(app, commands);
  register_train_timealloc(app, commands);
  register_bench(app, commands);
  register_sim(app, commands);
  register_validate(app, commands);
  register_fcu_bridge(app, commands);
}

int run_selected(CLI::App& app, const CommandList& commands) {
  for (const auto& [sub, run] : commands) {
    if (!sub->parsed()) continue;
    try {
      return run();
    } catch (const std::exception& e) {
      std::cerr << "loong " << sub->get_name() << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << app.help();
  return 1;
}

}  // namespace loong::cli
