#include "harness/cli/cli.h"
#include "harness/cli/cli_common.h"

#include <iostream>

namespace randcuts {

void add_list_command(CLI::App& app, Registry& registry) {
  auto json = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("list", "list the registered methods, their options and defaults");
  cmd->add_flag("--json", *json, "print the registry as JSON");
  cmd->callback([json, &registry] {
        if (*json) {
      Json out = Json::array();
      for (const auto& m : registry.methods()) {
        Json options = Json::array();
        for (const auto& o : m.options) options.push_back({{"name", o.name}, {"default", o.default_value}, {"help", o.help}});
        out.push_back({{"name", m.name}, {"kinds", m.kinds()}, {"description", m.description}, {"options", options}});
      }
      std::cout << out.dump(2) << "\n";
      return;
    }
    for (const auto& m : registry.methods()) {
      std::cout << m.name << "  [" << m.kinds() << "]\n    " << m.description << "\n";
      for (const auto& o : m.options) {
        std::cout << "    --set " << o.name << "=" << o.default_value << "\n        " << o.help << "\n";
      }
    }
  });
}

}  // namespace randcuts
