#pragma once
// Shared by the subcommands: default asset paths, pose parsing, atomic file output.
#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "officebot/render/context.hpp"
#include "officebot/render/lighting.hpp"
#include "officebot/robot/robot.hpp"
#include "officebot/world/office.hpp"

namespace officebot::app {

/// The folder of the shipped assets: $OFFICEBOT_ASSETS when set and not empty, else
/// share/officebot/assets of the prefix the running binary sits in (/proc/self/exe/../../share/...);
/// in the build tree that path links to the source tree's assets/ (docs/install.md).
std::filesystem::path assets_dir();

/// How --help shows a default under assets_dir(): "<assets>/RELATIVE", never this machine's path.
std::string asset_label(const std::string& relative);

/// "x,y,deg" (metres, degrees) or the name of one of the office's start poses.
robot::Pose2 parse_pose(const std::string& text, const world::OfficeModel& office);

/// Writes text to a temporary file beside `path`, then renames it over `path`.
void write_atomically(const std::filesystem::path& path, const std::string& text);

/// Makes (if needed) the output folder; refuses a path that exists and is not a folder.
void prepare_out_dir(const std::filesystem::path& dir);

void add_render_command(CLI::App& app);
void add_drive_command(CLI::App& app);
void add_episode_command(CLI::App& app);
/// validate, run, merge, report (cmd_lab.cpp).
void add_lab_commands(CLI::App& app);
void add_frames_command(CLI::App& app);
void add_perceive_command(CLI::App& app);
void add_bench_command(CLI::App& app);
/// office generate (cmd_office.cpp).
void add_office_command(CLI::App& app);
/// networks [--dot] (cmd_networks.cpp).
void add_networks_command(CLI::App& app);

/// The lighting of --lighting NAME and --background COLOUR over the office's own choice (either
/// empty: the office's); a bad name or colour is a CLI::ValidationError naming its option.
[[nodiscard]] render::Lighting lighting_option(const world::OfficeModel& office, const std::string& lighting,
                                               const std::string& background);

/// Adds --gl osmesa|egl to a command that renders (its value into `value`); the command's
/// callback calls gl_option(value) before it makes any context.
CLI::Option* add_gl_option(CLI::App& cmd, std::string& value);

/// The GL backend of --gl VALUE, else of $OFFICEBOT_GL, else OSMesa; exported as OFFICEBOT_GL so
/// that every context of this process (render::GlContext()) and of the processes it starts uses
/// it. An unknown name, in the option or the variable, is a CLI::ValidationError naming them and
/// the allowed values (exit 2); the EGL backend is tried once here, so that EGL missing at run
/// time is one render::GlError saying what to install (exit 1), before any work.
render::GlBackend gl_option(const std::string& value);

}  // namespace officebot::app
