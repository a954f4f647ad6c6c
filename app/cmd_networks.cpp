// officebot networks: what a module set holds (modules, behaviours, links), and with --dot its
// networks as a Graphviz graph (engine/behaviour/dot.hpp; docs/networks.md, "Drawing the networks").
#include <cstdio>
#include <memory>

#include "cli_common.hpp"
#include "officebot/behaviour/dot.hpp"
#include "officebot/behaviour/loader.hpp"

namespace officebot::app {
namespace {

struct NetworksArgs {
  std::string modules = (assets_dir() / "networks" / "paper.yaml").string();
  std::string module;
  std::string dot;
};

void run_networks(const NetworksArgs& a) {
  const behaviour::ModuleSet set = behaviour::load_module_set(a.modules);
  if (!a.module.empty() && !set.find(a.module)) {
    std::string known;
    for (const behaviour::Module& m : set.modules()) known += (known.empty() ? "" : ", ") + m.name();
    throw CLI::ValidationError("--module", "no module '" + a.module + "' in " + set.name() + " (its modules: " + known + ")");
  }
  if (!a.dot.empty()) {
    const std::string text = behaviour::to_dot(set, a.module);
    if (a.dot == "-") {
      std::fputs(text.c_str(), stdout);
    } else {
      write_atomically(a.dot, text);
      std::fprintf(stderr, "wrote %s\n", a.dot.c_str());
    }
    return;
  }
  std::printf("%s: %zu modules, %zu propositions\n", set.name().c_str(), set.modules().size(),
              set.vocabulary().propositions.size());
  for (const behaviour::Module& m : set.modules()) {
    if (!a.module.empty() && m.name() != a.module) continue;
    const behaviour::Network& n = m.network;
    std::printf("  %-16s %-6s %2zu behaviours, %2zu successor, %2zu predecessor, %2zu conflictor links\n",
                m.name().c_str(), m.role == behaviour::ModuleRole::Common ? "common" : "task", n.size(),
                n.successor_links().size(), n.predecessor_links().size(), n.conflictor_links().size());
  }
}

}  // namespace

void add_networks_command(CLI::App& app) {
  auto args = std::make_shared<NetworksArgs>();
  CLI::App* cmd = app.add_subcommand(
      "networks", "List a module set's modules, behaviours and links; with --dot, write its networks as a Graphviz graph");
  cmd->add_option("--modules", args->modules, "Module-set file (behaviour networks)")
      ->check(CLI::ExistingFile)
      ->default_str(asset_label("networks/paper.yaml"));
  cmd->add_option("--module", args->module, "Only this module");
  cmd->add_option("--dot", args->dot, "Write the Graphviz DOT graph to this file ('-': standard output)");
  cmd->callback([args] { run_networks(*args); });
}

}  // namespace officebot::app
