// officebot: the command line. Each subcommand lives in its own cmd_*.cpp.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cli_common.hpp"
#include "officebot/core/error.hpp"

namespace {

// Every command's help says what <assets> in its defaults stands for (docs/install.md).
void add_assets_footer(CLI::App& app) {
  app.footer("<assets>: $OFFICEBOT_ASSETS when set, else share/officebot/assets of the prefix this binary is installed in "
             "(bin/../share/officebot/assets; docs/install.md)");
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) add_assets_footer(*sub);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"officebot " OFFICEBOT_VERSION
               " - a headless experiment workstation for office delivery robots (Yoon & Cho, ICINCO 2012)",
                 "officebot"};  // the name in usage lines, not argv[0] (a build folder's path)
  app.require_subcommand(1);
  app.set_version_flag("--version", OFFICEBOT_VERSION);
  officebot::app::add_render_command(app);
  officebot::app::add_drive_command(app);
  officebot::app::add_episode_command(app);
  officebot::app::add_lab_commands(app);
  officebot::app::add_frames_command(app);
  officebot::app::add_perceive_command(app);
  officebot::app::add_bench_command(app);
  officebot::app::add_office_command(app);
  officebot::app::add_networks_command(app);
  add_assets_footer(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const officebot::LoadError& e) {
    std::fprintf(stderr, "officebot: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "officebot: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
