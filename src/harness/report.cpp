// Rendering a Report: Markdown (the paper's table), CSV, JSON and an SVG chart.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "flax/harness.hpp"
#include "flax/methods.hpp"
#include "base/markup.hpp"

namespace flax::harness {

using nlohmann::json;

namespace {

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

// "96.0%" or "96.0 ± 1.2%" with several seeds.
std::string percent(const Stat& stat, double scale) {
  std::string text = fixed(stat.mean * scale, 1);
  if (stat.seeds > 1) text += " ± " + fixed(stat.std * scale, 1);
  return text + "%";
}

std::string seconds(const Stat& stat) {
  std::string text = fixed(stat.mean, 2);
  if (stat.seeds > 1) text += " ± " + fixed(stat.std, 2);
  return text + " s";
}

std::string gain_text(const std::optional<Gain>& gain, bool sr) {
  if (!gain) return "";
  if (sr ? !gain->sr_defined : !gain->wpt_defined) return "n/a";
  double value = sr ? gain->sr_gain_pct : gain->wpt_reduction_pct;
  std::string text = fixed(value, 1);
  if (value >= 0) text.insert(text.begin(), '+');
  text += '%';
  return text;
}

std::string budget_text(double budget) {
  std::ostringstream out;
  out << budget << " s";
  return out.str();
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + "\"";
}

json stat_json(const Stat& stat, double scale) {
  return json{{"mean", stat.mean * scale}, {"std", stat.std * scale}, {"seeds", stat.seeds}};
}

json cell_json(const Cell& cell) {
  return json{{"sr_pct", stat_json(cell.sr, 100)}, {"wpt_s", stat_json(cell.wpt_s, 1)},
              {"wpt_pct", stat_json(cell.wpt_pct, 1)}, {"runs", cell.runs},
              {"solved", cell.solved}, {"statuses", cell.statuses}};
}

json gain_json(const std::optional<Gain>& gain) {
  if (!gain) return nullptr;
  return json{{"sr_gain_pct", gain->sr_defined ? json(gain->sr_gain_pct) : json(nullptr)},
              {"wpt_reduction_pct",
               gain->wpt_defined ? json(gain->wpt_reduction_pct) : json(nullptr)}};
}

bool has_gain(const Report& report) { return report.average_gain.has_value(); }

}  // namespace

namespace {

// Step kinds in pipeline order, then any others alphabetically.
std::vector<std::string> reported_step_kinds(const Report& report) {
  std::set<std::string> seen;
  for (const auto& [method, time] : report.time_breakdown) {
    for (const auto& [step, seconds] : time.step_seconds) seen.insert(step);
  }
  std::vector<std::string> kinds;
  for (StepKind kind : flax::step_kinds()) {
    if (seen.erase(to_string(kind)) != 0) kinds.push_back(to_string(kind));
  }
  kinds.insert(kinds.end(), seen.begin(), seen.end());
  return kinds;
}

// Mean seconds per run in each step kind and outside them, and which step found the plans.
std::string render_time_breakdown(const Report& report) {
  if (report.time_breakdown.empty()) return "";
  const std::vector<std::string> kinds = reported_step_kinds(report);
  bool ground = false;
  for (const auto& [method, time] : report.time_breakdown) ground = ground || time.ground_recorded;
  std::ostringstream out;
  out << "Where the time goes: mean seconds per run over all suites and seeds (in brackets: "
         "attempts per run).\n\n| Method | Runs |";
  for (const std::string& kind : kinds) out << " " << kind << " |";
  if (ground) out << " of which grounding |";
  out << " other | harness | plans found by |\n|---|---:|";
  for (size_t i = 0; i < kinds.size() + (ground ? 1 : 0) + 2; ++i) out << "---:|";
  out << "---|\n";
  for (const std::string& method : report.methods) {
    auto it = report.time_breakdown.find(method);
    if (it == report.time_breakdown.end()) continue;
    const TimeBreakdown& time = it->second;
    const double runs = static_cast<double>(std::max<int64_t>(1, time.runs));
    out << "| " << method << " | " << time.runs << " |";
    for (const std::string& kind : kinds) {
      auto seconds = time.step_seconds.find(kind);
      if (seconds == time.step_seconds.end()) {
        out << " - |";
        continue;
      }
      out << " " << fixed(seconds->second / runs, 3) << " ["
          << fixed(static_cast<double>(time.step_count.at(kind)) / runs, 2) << "] |";
    }
    if (ground) {
      out << " " << (time.ground_recorded ? fixed(time.ground_seconds / runs, 3) : "-") << " |";
    }
    const double timed = static_cast<double>(std::max<int64_t>(1, time.with_planner_time));
    out << " " << fixed(time.other_seconds / timed, 3) << " | "
        << fixed(time.harness_seconds / timed, 3) << " |";
    bool first = true;
    for (const std::string& kind : kinds) {
      auto found = time.solved_by.find(kind);
      if (found == time.solved_by.end()) continue;
      out << (first ? " " : ", ") << kind << " " << found->second;
      first = false;
    }
    out << (first ? " - |" : " |") << "\n";
  }
  out << "\nother: the planner's time outside its planning steps (parsing, GNN scoring, "
         "restricting, validating on the full task); harness: process start and reaping.\n\n";
  return out.str();
}

}  // namespace

std::string render_markdown(const Report& report) {
  std::ostringstream out;
  int seeds = 0;
  for (const auto& [method, cell] : report.average) seeds = std::max(seeds, cell.sr.seeds);
  out << "| Suite | Budget | Tasks |";
  for (const std::string& method : report.methods) out << " " << method << " SR | " << method
                                                       << " WPT |";
  if (has_gain(report)) out << " Flax vs PLOI: SR gain | WPT reduction |";
  out << "\n|---|---:|---:|";
  for (size_t i = 0; i < report.methods.size(); ++i) out << "---:|---:|";
  if (has_gain(report)) out << "---:|---:|";
  out << "\n";
  for (const SuiteTable& table : report.suites) {
    out << "| " << table.suite << " | " << budget_text(table.budget) << " | " << table.tasks
        << " |";
    for (const std::string& method : report.methods) {
      auto it = table.cells.find(method);
      if (it == table.cells.end()) {
        out << " - | - |";
        continue;
      }
      out << " " << percent(it->second.sr, 100) << " | " << seconds(it->second.wpt_s) << " ("
          << percent(it->second.wpt_pct, 1) << ") |";
    }
    if (has_gain(report)) {
      out << " " << gain_text(table.gain, true) << " | " << gain_text(table.gain, false) << " |";
    }
    out << "\n";
  }
  if (!report.suites.empty()) {
    out << "| **Average** | | |";
    for (const std::string& method : report.methods) {
      const Cell& cell = report.average.at(method);
      out << " " << percent(cell.sr, 100) << " | " << percent(cell.wpt_pct, 1) << " |";
    }
    if (has_gain(report)) {
      out << " " << gain_text(report.average_gain, true) << " | "
          << gain_text(report.average_gain, false) << " |";
    }
    out << "\n";
  }
  out << "\nSR: share of runs solved with a valid plan within the budget. WPT: mean time per run, a "
         "failed run counting as the full budget (in parentheses: as a share of the budget; the "
         "average row averages that share over suites).";
  if (seeds > 1) out << " Values are mean ± standard deviation over " << seeds << " seeds.";
  out << "\n\n";

  // Why runs failed, per method: the first thing to look at when a number surprises.
  std::set<std::string> statuses;
  for (const auto& [method, cell] : report.average) {
    for (const auto& [status, count] : cell.statuses) statuses.insert(status);
  }
  if (!report.methods.empty()) {
    out << "| Method | Runs |";
    for (const std::string& status : statuses) out << " " << status << " |";
    out << "\n|---|---:|";
    for (size_t i = 0; i < statuses.size(); ++i) out << "---:|";
    out << "\n";
    for (const std::string& method : report.methods) {
      const Cell& cell = report.average.at(method);
      out << "| " << method << " | " << cell.runs << " |";
      for (const std::string& status : statuses) {
        auto it = cell.statuses.find(status);
        out << " " << (it == cell.statuses.end() ? 0 : it->second) << " |";
      }
      out << "\n";
    }
    out << "\n";
  }
  out << render_time_breakdown(report);
  out << render_resources(report);
  out << report.rows << " runs";
  if (report.duplicates > 0) out << " (" << report.duplicates << " duplicate rows superseded)";
  if (report.overhead_median_s) {
    out << "; harness overhead per run: median " << fixed(*report.overhead_median_s * 1000, 1)
        << " ms";
  }
  out << ".\n";
  if (!report.invalid_plans.empty()) {
    out << "\n**WARNING: " << report.invalid_plans.size()
        << " invalid plan(s), counted as failures:**\n\n";
    for (const std::string& line : report.invalid_plans) out << "- " << line << "\n";
  }
  for (const std::string& warning : report.warnings) out << "\nNote: " << warning << "\n";
  return out.str();
}

std::string render_csv(const Report& report) {
  std::ostringstream out;
  out << "suite,budget_s,tasks,method,runs,solved,seeds,sr_pct_mean,sr_pct_std,wpt_s_mean,"
         "wpt_s_std,wpt_pct_mean,wpt_pct_std,sr_gain_over_ploi_pct,wpt_reduction_vs_ploi_pct\n";
  auto row = [&](const std::string& suite, const std::string& budget, const std::string& tasks,
                 const std::string& method, const Cell& cell, const std::optional<Gain>& gain) {
    out << csv_field(suite) << "," << budget << "," << tasks << "," << csv_field(method) << ","
        << cell.runs << "," << cell.solved << "," << cell.sr.seeds << ","
        << fixed(cell.sr.mean * 100, 4) << "," << fixed(cell.sr.std * 100, 4) << ","
        << fixed(cell.wpt_s.mean, 4) << "," << fixed(cell.wpt_s.std, 4) << ","
        << fixed(cell.wpt_pct.mean, 4) << "," << fixed(cell.wpt_pct.std, 4) << ",";
    if (method == "flax" && gain) {
      if (gain->sr_defined) out << fixed(gain->sr_gain_pct, 4);
      out << ",";
      if (gain->wpt_defined) out << fixed(gain->wpt_reduction_pct, 4);
    } else {
      out << ",";
    }
    out << "\n";
  };
  for (const SuiteTable& table : report.suites) {
    for (const std::string& method : report.methods) {
      auto it = table.cells.find(method);
      if (it == table.cells.end()) continue;
      std::ostringstream budget;
      budget << table.budget;
      row(table.suite, budget.str(), std::to_string(table.tasks), method, it->second, table.gain);
    }
  }
  for (const std::string& method : report.methods) {
    row("average", "", "", method, report.average.at(method), report.average_gain);
  }
  return out.str();
}

std::string render_json(const Report& report) {
  json j;
  j["methods"] = report.methods;
  json suites = json::array();
  for (const SuiteTable& table : report.suites) {
    json cells = json::object();
    for (const auto& [method, cell] : table.cells) cells[method] = cell_json(cell);
    suites.push_back(json{{"suite", table.suite}, {"budget_s", table.budget},
                          {"tasks", table.tasks}, {"methods", cells},
                          {"flax_vs_ploi", gain_json(table.gain)}});
  }
  j["suites"] = suites;
  json average = json::object();
  for (const auto& [method, cell] : report.average) {
    json c = cell_json(cell);
    c.erase("wpt_s");  // seconds of suites with different budgets do not average meaningfully
    average[method] = c;
  }
  j["average"] = average;
  j["average_flax_vs_ploi"] = gain_json(report.average_gain);
  j["rows"] = report.rows;
  j["duplicates"] = report.duplicates;
  j["invalid_plans"] = report.invalid_plans;
  j["harness_overhead_median_s"] =
      report.overhead_median_s ? json(*report.overhead_median_s) : json(nullptr);
  json resources = json::object();
  for (const auto& [method, f] : report.resources) {
    resources[method] = {{"runs", f.runs}, {"at_budget", f.at_budget},
                         {"over_20ms", f.over_20ms}, {"overrun_p50_s", f.overrun_p50_s},
                         {"overrun_p99_s", f.overrun_p99_s}, {"overrun_max_s", f.overrun_max_s},
                         {"peak_memory_p50_kb", f.peak_memory_p50_kb},
                         {"peak_memory_p99_kb", f.peak_memory_p99_kb},
                         {"peak_memory_max_kb", f.peak_memory_max_kb}};
  }
  j["resources"] = std::move(resources);
  json breakdown = json::object();
  for (const auto& [method, time] : report.time_breakdown) {
    json steps = json::object();
    for (const auto& [step, seconds] : time.step_seconds) {
      steps[step] = json{{"seconds", seconds}, {"attempts", time.step_count.at(step)}};
    }
    breakdown[method] = json{{"runs", time.runs},
                             {"steps", steps},
                             {"ground_seconds", time.ground_recorded ? json(time.ground_seconds)
                                                                     : json(nullptr)},
                             {"other_seconds", time.other_seconds},
                             {"harness_seconds", time.harness_seconds},
                             {"plans_found_by", time.solved_by}};
  }
  j["time_breakdown"] = breakdown;  // sums over all runs of each method
  j["hardware"] = json{{"cpu_models", report.cpu_models}, {"nodes", report.nodes}};
  j["warnings"] = report.warnings;
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

// ---------------------------------------------------------------------------------------------
// The chart: one panel per suite, fraction solved by time t (a step function) per method.

namespace {

const char* method_color(const std::string& method, size_t index) {
  static const char* palette[] = {"#7f7f7f", "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728",
                                  "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"};
  static const std::vector<std::string> fixed_methods = method_names();
  auto it = std::find(fixed_methods.begin(), fixed_methods.end(), method);
  if (it != fixed_methods.end()) return palette[it - fixed_methods.begin()];
  return palette[5 + index % 5];
}


std::string tick_label(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

std::string render_svg(const Report& report, bool log_time) {
  constexpr double kPanelWidth = 420, kPanelHeight = 300;
  constexpr double kLeft = 60, kRight = 20, kTop = 36, kBottom = 48;
  constexpr double kLegendHeight = 34;
  const size_t panels = std::max<size_t>(1, report.suites.size());
  const size_t columns = std::min<size_t>(panels, 2);
  const size_t rows = (panels + columns - 1) / columns;
  const double width = kPanelWidth * static_cast<double>(columns);
  const double height = kLegendHeight + kPanelHeight * static_cast<double>(rows);

  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height
      << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";

  // Legend, shared by all panels.
  double legend_x = 16;
  for (size_t m = 0; m < report.methods.size(); ++m) {
    const char* color = method_color(report.methods[m], m);
    out << "<line x1=\"" << legend_x << "\" y1=\"18\" x2=\"" << legend_x + 24
        << "\" y2=\"18\" stroke=\"" << color << "\" stroke-width=\"2.5\"/>\n";
    out << "<text x=\"" << legend_x + 30 << "\" y=\"22\">" << markup_escape(report.methods[m])
        << "</text>\n";
    legend_x += 40 + 8 * static_cast<double>(report.methods[m].size()) + 16;
  }

  for (size_t p = 0; p < report.suites.size(); ++p) {
    const SuiteTable& table = report.suites[p];
    const double ox = kPanelWidth * static_cast<double>(p % columns);
    const double oy = kLegendHeight + kPanelHeight * static_cast<double>(p / columns);
    const double plot_w = kPanelWidth - kLeft - kRight;
    const double plot_h = kPanelHeight - kTop - kBottom;
    const double budget = table.budget > 0 ? table.budget : 1;
    // Log scale starts at a power of ten below the fastest solve (at least budget / 10^4).
    double low = budget / 1000;
    if (log_time) {
      auto times = report.solve_times.find(table.suite);
      if (times != report.solve_times.end()) {
        for (const auto& [method, data] : times->second) {
          if (!data.first.empty() && data.first.front() > 0) low = std::min(low, data.first.front());
        }
      }
      low = std::max(std::pow(10.0, std::floor(std::log10(low))), budget / 1e4);
    }
    auto x_of = [&](double t) {
      double fraction = log_time
                            ? (std::log10(std::max(t, low)) - std::log10(low)) /
                                  (std::log10(budget) - std::log10(low))
                            : t / budget;
      return ox + kLeft + std::clamp(fraction, 0.0, 1.0) * plot_w;
    };
    auto y_of = [&](double fraction) { return oy + kTop + (1 - fraction) * plot_h; };

    out << "<g>\n<text x=\"" << ox + kLeft + plot_w / 2 << "\" y=\"" << oy + 20
        << "\" text-anchor=\"middle\" font-weight=\"bold\">" << markup_escape(table.suite) << " ("
        << tick_label(table.budget) << " s budget)</text>\n";
    // Grid and ticks.
    for (int i = 0; i <= 5; ++i) {
      double fraction = i / 5.0;
      double y = y_of(fraction);
      out << "<line x1=\"" << ox + kLeft << "\" y1=\"" << y << "\" x2=\"" << ox + kLeft + plot_w
          << "\" y2=\"" << y << "\" stroke=\"#e0e0e0\"/>\n";
      out << "<text x=\"" << ox + kLeft - 6 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
          << i * 20 << "%</text>\n";
    }
    std::vector<double> x_ticks;
    if (log_time) {
      for (double t = low; t <= budget * 1.0001; t *= 10) x_ticks.push_back(t);
      if (x_ticks.back() < budget * 0.999) x_ticks.push_back(budget);
    } else {
      for (int i = 0; i <= 5; ++i) x_ticks.push_back(budget * i / 5.0);
    }
    for (double t : x_ticks) {
      double x = x_of(t);
      out << "<line x1=\"" << x << "\" y1=\"" << y_of(0) << "\" x2=\"" << x << "\" y2=\""
          << y_of(0) + 5 << "\" stroke=\"black\"/>\n";
      out << "<text x=\"" << x << "\" y=\"" << y_of(0) + 18 << "\" text-anchor=\"middle\">"
          << tick_label(t) << "</text>\n";
    }
    out << "<rect x=\"" << ox + kLeft << "\" y=\"" << oy + kTop << "\" width=\"" << plot_w
        << "\" height=\"" << plot_h << "\" fill=\"none\" stroke=\"black\"/>\n";
    out << "<text x=\"" << ox + kLeft + plot_w / 2 << "\" y=\"" << oy + kPanelHeight - 12
        << "\" text-anchor=\"middle\">planning time (s" << (log_time ? ", log scale" : "")
        << ")</text>\n";
    out << "<text transform=\"translate(" << ox + 16 << " " << oy + kTop + plot_h / 2
        << ") rotate(-90)\" text-anchor=\"middle\">success rate</text>\n";

    auto suite_times = report.solve_times.find(table.suite);
    for (size_t m = 0; m < report.methods.size(); ++m) {
      const std::string& method = report.methods[m];
      if (suite_times == report.solve_times.end()) continue;
      auto data = suite_times->second.find(method);
      if (data == suite_times->second.end() || data->second.second == 0) continue;
      const std::vector<double>& times = data->second.first;
      const double runs = static_cast<double>(data->second.second);
      std::ostringstream path;
      path << "M" << x_of(log_time ? low : 0) << "," << y_of(0);
      for (size_t i = 0; i < times.size(); ++i) {
        double x = x_of(times[i]);
        path << " L" << x << "," << y_of(static_cast<double>(i) / runs) << " L" << x << ","
             << y_of(static_cast<double>(i + 1) / runs);
      }
      path << " L" << x_of(budget) << "," << y_of(static_cast<double>(times.size()) / runs);
      out << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\"" << method_color(method, m)
          << "\" stroke-width=\"2\"><title>" << markup_escape(method) << ": "
          << times.size() << "/" << data->second.second << " solved</title></path>\n";
    }
    out << "</g>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace flax::harness
