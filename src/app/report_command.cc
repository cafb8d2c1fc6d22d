// `sfnn-bench report RUN_DIR`: the run's one self-contained HTML page.

#include <memory>

#include "app/commands.h"
#include "core/files.h"
#include "core/log.h"
#include "report/html_report.h"

namespace sfnn::app {

void add_report_command(CLI::App& app) {
  struct Args {
    std::string run_dir;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  CLI::App* command = app.add_subcommand(
      "report",
      "Write RUN_DIR/report.html: Table II beside the paper's, the plots, the filmstrips, every "
      "trial and the provenance, in one page with nothing beside it");
  command->add_option("run_dir", args->run_dir, "Run folder (of `run`, or a results/ copy)")
      ->required();
  command->add_option("--out", args->out, "The page (default: RUN_DIR/report.html)");
  command->callback([args] {
    report::write_html_report(args->run_dir, args->out);
    log_info(args->run_dir + " -> " +
             (args->out.empty() ? path_in(args->run_dir, "report.html") : args->out));
  });
}

}  // namespace sfnn::app
