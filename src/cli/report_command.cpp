// `flax report`: the paper's table (SR and WPT per suite and method) from benchmark results.
#include <fstream>
#include <iostream>

#include "cli/command.hpp"
#include "flax/harness.hpp"
#include "flax/errors.hpp"
#include "flax/slurm.hpp"

namespace flax::cli {
namespace {

struct ReportArgs {
  std::vector<std::string> files;
  std::string format = "md", svg, out, time = "wall", scaling;
  bool svg_log = false;
};

void write_text(const std::string& path, const std::string& text) {
  std::ofstream file(path, std::ios::binary);
  file << text;
  if (!file) throw FlaxError(ExitCode::kBadInput, "flax report: cannot write " + path);
}

int run(const ReportArgs& args) {
  std::vector<harness::Row> rows;
  std::vector<std::string> sweep_notes;  // what a sweep folder misses, for the report's notes
  for (const std::string& path : args.files) {
    if (slurm::is_sweep_dir(path)) {
      // A sweep folder: its shards, checked against the sweep's run list.
      slurm::Collection collection = slurm::collect_sweep(path);
      for (const std::string& warning : collection.warnings) std::cerr << "flax report: " << warning << "\n";
      if (!collection.complete()) {
        std::string text = slurm::describe(collection, 5);
        std::cerr << "flax report: sweep " << path << " is incomplete: " << text;
        for (char& c : text) c = c == '\n' ? ' ' : c;
        sweep_notes.push_back("sweep " + path + " is INCOMPLETE: " + text +
                              "(flax bench --collect DIR --resume reruns the missing shards)");
      }
      rows.insert(rows.end(), collection.rows.begin(), collection.rows.end());
      continue;
    }
    std::ifstream probe(path);
    if (!probe) throw FlaxError(ExitCode::kBadInput, "flax report: cannot read " + path);
    harness::ResultsFile file = harness::read_results(path);
    for (const std::string& warning : file.warnings) std::cerr << "flax report: " << warning << "\n";
    rows.insert(rows.end(), file.rows.begin(), file.rows.end());
  }
  if (rows.empty()) throw FlaxError(ExitCode::kBadInput, "flax report: no result rows");
  harness::Report report = harness::make_report(
      rows, args.time == "planner" ? harness::TimeSource::kPlanner : harness::TimeSource::kWall);
  report.warnings.insert(report.warnings.begin(), sweep_notes.begin(), sweep_notes.end());
  std::string text = args.format == "csv"    ? harness::render_csv(report)
                     : args.format == "json" ? harness::render_json(report)
                                             : harness::render_markdown(report);
  if (args.out.empty()) {
    std::cout << text;
  } else {
    write_text(args.out, text);
  }
  if (!args.svg.empty()) write_text(args.svg, harness::render_svg(report, args.svg_log));
  if (!args.scaling.empty()) {
    const std::vector<harness::ScalingSeries> series = harness::scaling_series(rows);
    if (series.empty()) {
      throw FlaxError(ExitCode::kBadInput,
                      "flax report --scaling: no suite name holds a size such as 30x30");
    }
    write_text(args.scaling + ".md", harness::render_scaling_markdown(series));
    write_text(args.scaling + ".svg", harness::render_scaling_svg(series));
  }
  if (!report.invalid_plans.empty()) {
    std::cerr << "flax report: WARNING: " << report.invalid_plans.size()
              << " invalid plan(s) in the results (counted as failures)\n";
  }
  return 0;
}

std::function<int()> setup(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  app.add_option("results", args->files,
                 "Results files of flax bench (JSON Lines; merged), or sweep folders of flax "
                 "bench --slurm (their shards, checked for missing runs)")
      ->required()
      ->expected(1, INT_MAX);
  app.add_option("--format", args->format, "md (default), csv or json")
      ->check(CLI::IsMember({"md", "csv", "json"}));
  app.add_option("--out", args->out, "Write the table here instead of stdout");
  app.add_option("--svg", args->svg, "Also write the success-rate-over-time chart (SVG)");
  app.add_flag("--svg-log", args->svg_log, "Log-scale time axis in the chart");
  app.add_option("--scaling", args->scaling,
                 "Also write PREFIX.md and PREFIX.svg: time and peak memory against the number "
                 "of cells of suites named by size (30x30, 30x30-full: series 'METHOD full')");
  app.add_option("--time", args->time,
                 "Which time WPT uses: wall (measured by the harness, default) or planner "
                 "(the planner's own total_seconds)")
      ->check(CLI::IsMember({"wall", "planner"}));
  return [args] { return run(*args); };
}

const bool registered = register_command(
    {"report", "Tabulate flax bench results: SR and WPT per suite and method, SVG chart", setup});

}  // namespace
}  // namespace flax::cli
