#pragma once

#include <CLI/CLI.hpp>

namespace sfnn::app {

// Each subcommand adds itself to the application; its callback throws sfnn::Error on failure.
void add_check_command(CLI::App& app);
void add_detect_command(CLI::App& app);
void add_detect_sweep_command(CLI::App& app);
void add_explore_command(CLI::App& app);
void add_robot_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_run_command(CLI::App& app);
void add_scan_command(CLI::App& app);
void add_scene_command(CLI::App& app);
void add_snapshot_command(CLI::App& app);
void add_validate_command(CLI::App& app);

}  // namespace sfnn::app
