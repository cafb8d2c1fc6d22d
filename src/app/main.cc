// sfnn-bench: the command line of the simulation benchmark. Exit codes follow sysexits.h:
// 0 ok, 2 usage, 65 bad data, 66 missing input, 74 I/O error.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "app/commands.h"
#include "core/error.h"
#include "core/log.h"
#ifdef SFNN_WITH_PYTHON
#include "python/python_strategy.h"
#endif

int main(int argc, char** argv) {
  CLI::App app{
      "sfnn-bench: key-feature exploration benchmark for an inchworm climbing robot "
      "in steel box girders (after Paul et al., SFNN)"};
  app.require_subcommand(1);
#ifdef SFNN_WITH_PYTHON
  sfnn::python::register_python_strategies();
#endif
  bool quiet = false, verbose = false;
  CLI::Option* quiet_flag = app.add_flag("-q,--quiet", quiet, "Print errors only");
  app.add_flag("-v,--verbose", verbose, "Print debug lines too (a family scene's redraws)")
      ->excludes(quiet_flag);
  app.parse_complete_callback([&quiet, &verbose]() {
    if (quiet) sfnn::set_log_level(sfnn::LogLevel::kWarning);
    if (verbose) sfnn::set_log_level(sfnn::LogLevel::kDebug);
  });
  sfnn::app::add_check_command(app);
  sfnn::app::add_detect_command(app);
  sfnn::app::add_detect_sweep_command(app);
  sfnn::app::add_explore_command(app);
  sfnn::app::add_robot_command(app);
  sfnn::app::add_report_command(app);
  sfnn::app::add_run_command(app);
  sfnn::app::add_scan_command(app);
  sfnn::app::add_scene_command(app);
  sfnn::app::add_snapshot_command(app);
  sfnn::app::add_validate_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return static_cast<int>(sfnn::ExitCode::kUsage);
  } catch (const sfnn::Error& e) {
    std::fprintf(stderr, "sfnn-bench: error: %s\n", e.what());
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sfnn-bench: internal error: %s\n", e.what());
    return 70;  // EX_SOFTWARE
  }
  return 0;
}
