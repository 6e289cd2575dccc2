// Growth with the task's size (flax report --scaling): per series and maze size, the success
// rate, the median time and the peak memory, a log-log chart of both against the number of
// cells, and the fitted growth exponents.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "flax/harness.hpp"

namespace flax::harness {
namespace {

// "30x30-full" -> (900, "full"); the first "NxM" of the name, the label the rest of it without
// separators at its ends; no size: (0, "").
std::pair<int64_t, std::string> size_of_suite(const std::string& suite) {
  for (size_t i = 0; i < suite.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(suite[i]))) continue;
    if (i > 0 && std::isdigit(static_cast<unsigned char>(suite[i - 1]))) continue;
    size_t j = i;
    while (j < suite.size() && std::isdigit(static_cast<unsigned char>(suite[j]))) ++j;
    if (j >= suite.size() || suite[j] != 'x' || j - i > 6) continue;
    size_t k = j + 1;
    while (k < suite.size() && std::isdigit(static_cast<unsigned char>(suite[k]))) ++k;
    if (k == j + 1 || k - j - 1 > 6) continue;
    const int64_t cells = std::stoll(suite.substr(i, j - i)) * std::stoll(suite.substr(j + 1, k - j - 1));
    std::string label = suite.substr(0, i) + suite.substr(k);
    auto separator = [](char c) { return c == '-' || c == '_' || c == ' ' || c == '/'; };
    while (!label.empty() && separator(label.front())) label.erase(label.begin());
    while (!label.empty() && separator(label.back())) label.pop_back();
    return {cells, label};
  }
  return {0, ""};
}

// Least-squares slope of log(y) against log(x), over the points with y > 0.
std::optional<double> log_log_slope(const std::vector<std::pair<double, double>>& points) {
  std::vector<std::pair<double, double>> logs;
  for (auto [x, y] : points) {
    if (x > 0 && y > 0) logs.emplace_back(std::log(x), std::log(y));
  }
  if (logs.size() < 2) return std::nullopt;
  double mx = 0, my = 0;
  for (auto [x, y] : logs) {
    mx += x;
    my += y;
  }
  mx /= static_cast<double>(logs.size());
  my /= static_cast<double>(logs.size());
  double sxy = 0, sxx = 0;
  for (auto [x, y] : logs) {
    sxy += (x - mx) * (y - my);
    sxx += (x - mx) * (x - mx);
  }
  if (sxx <= 0) return std::nullopt;
  return sxy / sxx;
}

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

}  // namespace

std::vector<ScalingSeries> scaling_series(const std::vector<Row>& rows) {
  // series name -> cells -> rows
  std::map<std::string, std::map<int64_t, std::vector<const Row*>>> groups;
  std::vector<std::string> order;
  for (const Row& row : rows) {
    const auto [cells, label] = size_of_suite(row.suite);
    if (cells <= 0) continue;
    const std::string name = label.empty() ? row.method : row.method + " " + label;
    if (!groups.count(name)) order.push_back(name);
    groups[name][cells].push_back(&row);
  }
  std::vector<ScalingSeries> out;
  for (const std::string& name : order) {
    ScalingSeries series;
    series.name = name;
    std::vector<std::pair<double, double>> times, memory;
    for (const auto& [cells, group] : groups[name]) {
      ScalingPoint point;
      point.cells = cells;
      point.runs = static_cast<int64_t>(group.size());
      std::vector<double> time, cpu, peak;
      for (const Row* row : group) {
        point.solved += row->solved ? 1 : 0;
        time.push_back(row->time_s);
        cpu.push_back(row->cpu_s);
        peak.push_back(static_cast<double>(row->peak_memory_kb) / 1024.0);
        point.budget_s = std::max(point.budget_s, row->budget);
      }
      point.median_time_s = median(time);
      point.median_cpu_s = median(cpu);
      point.median_peak_mb = median(peak);
      point.max_peak_mb = *std::max_element(peak.begin(), peak.end());
      times.emplace_back(static_cast<double>(cells), point.median_cpu_s);
      memory.emplace_back(static_cast<double>(cells), point.median_peak_mb);
      series.points.push_back(point);
    }
    series.cpu_exponent = log_log_slope(times);
    series.memory_exponent = log_log_slope(memory);
    out.push_back(std::move(series));
  }
  return out;
}

std::string render_scaling_markdown(const std::vector<ScalingSeries>& series) {
  std::ostringstream out;
  out << "| series | cells | runs | solved | SR | median wall s | median CPU s | median peak MB | "
         "max peak MB |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const ScalingSeries& s : series) {
    for (const ScalingPoint& p : s.points) {
      out << "| " << s.name << " | " << p.cells << " | " << p.runs << " | " << p.solved << " | "
          << fixed(p.runs > 0 ? static_cast<double>(p.solved) / static_cast<double>(p.runs) : 0, 2)
          << " | " << fixed(p.median_time_s, 2) << " | " << fixed(p.median_cpu_s, 2) << " | "
          << fixed(p.median_peak_mb, 0) << " | " << fixed(p.max_peak_mb, 0) << " |\n";
    }
  }
  out << "\nGrowth (least-squares slope of log median against log cells; y ~ cells^k):\n\n";
  for (const ScalingSeries& s : series) {
    out << "- " << s.name << ": CPU time k = "
        << (s.cpu_exponent ? fixed(*s.cpu_exponent, 2) : std::string("n/a"))
        << ", peak memory k = "
        << (s.memory_exponent ? fixed(*s.memory_exponent, 2) : std::string("n/a")) << "\n";
  }
  return out.str();
}

std::string render_scaling_svg(const std::vector<ScalingSeries>& series) {
  constexpr double kPanelWidth = 440, kPanelHeight = 320;
  constexpr double kLeft = 64, kRight = 20, kTop = 36, kBottom = 48, kLegend = 34;
  static const char* palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                  "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#7f7f7f"};
  const double width = 2 * kPanelWidth, height = kLegend + kPanelHeight;
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height
      << "\" font-family=\"Helvetica, Arial, sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  double legend_x = 16;
  for (size_t s = 0; s < series.size(); ++s) {
    out << "<line x1=\"" << legend_x << "\" y1=\"18\" x2=\"" << legend_x + 24
        << "\" y2=\"18\" stroke=\"" << palette[s % 10] << "\" stroke-width=\"2.5\"/>\n"
        << "<text x=\"" << legend_x + 30 << "\" y=\"22\">" << escaped(series[s].name) << "</text>\n";
    legend_x += 46 + 7 * static_cast<double>(series[s].name.size());
  }
  double min_cells = 1e18, max_cells = 0;
  for (const ScalingSeries& s : series) {
    for (const ScalingPoint& p : s.points) {
      min_cells = std::min(min_cells, static_cast<double>(p.cells));
      max_cells = std::max(max_cells, static_cast<double>(p.cells));
    }
  }
  if (max_cells <= 0) {
    out << "</svg>\n";
    return out.str();
  }
  if (max_cells <= min_cells) max_cells = min_cells * 2;
  struct Panel {
    const char* title;
    const char* axis;
    double (*value)(const ScalingPoint&);
  };
  const Panel panels[] = {
      {"median CPU time per run", "CPU s (log scale)",
       [](const ScalingPoint& p) { return p.median_cpu_s; }},
      {"median peak memory per run", "MB (log scale)",
       [](const ScalingPoint& p) { return p.median_peak_mb; }},
  };
  for (size_t k = 0; k < 2; ++k) {
    const Panel& panel = panels[k];
    const double ox = kPanelWidth * static_cast<double>(k), oy = kLegend;
    const double plot_w = kPanelWidth - kLeft - kRight, plot_h = kPanelHeight - kTop - kBottom;
    double low = 1e18, high = 0;
    for (const ScalingSeries& s : series) {
      for (const ScalingPoint& p : s.points) {
        const double v = panel.value(p);
        if (v > 0) {
          low = std::min(low, v);
          high = std::max(high, v);
        }
      }
    }
    if (high <= 0) {
      low = 0.01;
      high = 1;
    }
    low = std::pow(10.0, std::floor(std::log10(low)));
    high = std::pow(10.0, std::ceil(std::log10(high)));
    if (high <= low) high = low * 10;
    auto x_of = [&](double cells) {
      return ox + kLeft + (std::log(cells) - std::log(min_cells)) /
                              (std::log(max_cells) - std::log(min_cells)) * plot_w;
    };
    auto y_of = [&](double v) {
      const double f = (std::log10(std::max(v, low)) - std::log10(low)) /
                       (std::log10(high) - std::log10(low));
      return oy + kTop + (1 - f) * plot_h;
    };
    out << "<g>\n<text x=\"" << ox + kLeft + plot_w / 2 << "\" y=\"" << oy + 20
        << "\" text-anchor=\"middle\" font-weight=\"bold\">" << panel.title << "</text>\n";
    for (double v = low; v <= high * 1.0001; v *= 10) {
      out << "<line x1=\"" << ox + kLeft << "\" y1=\"" << y_of(v) << "\" x2=\""
          << ox + kLeft + plot_w << "\" y2=\"" << y_of(v) << "\" stroke=\"#e0e0e0\"/>\n"
          << "<text x=\"" << ox + kLeft - 6 << "\" y=\"" << y_of(v) + 4
          << "\" text-anchor=\"end\">" << v << "</text>\n";
    }
    std::vector<int64_t> ticks;
    for (const ScalingSeries& s : series) {
      for (const ScalingPoint& p : s.points) ticks.push_back(p.cells);
    }
    std::sort(ticks.begin(), ticks.end());
    ticks.erase(std::unique(ticks.begin(), ticks.end()), ticks.end());
    for (int64_t cells : ticks) {
      const double x = x_of(static_cast<double>(cells));
      out << "<line x1=\"" << x << "\" y1=\"" << y_of(low) << "\" x2=\"" << x << "\" y2=\""
          << y_of(low) + 5 << "\" stroke=\"black\"/>\n<text x=\"" << x << "\" y=\""
          << y_of(low) + 18 << "\" text-anchor=\"middle\">" << cells << "</text>\n";
    }
    out << "<rect x=\"" << ox + kLeft << "\" y=\"" << oy + kTop << "\" width=\"" << plot_w
        << "\" height=\"" << plot_h << "\" fill=\"none\" stroke=\"black\"/>\n"
        << "<text x=\"" << ox + kLeft + plot_w / 2 << "\" y=\"" << oy + kPanelHeight - 12
        << "\" text-anchor=\"middle\">cells (n x n, log scale)</text>\n"
        << "<text transform=\"translate(" << ox + 16 << " " << oy + kTop + plot_h / 2
        << ") rotate(-90)\" text-anchor=\"middle\">" << panel.axis << "</text>\n";
    for (size_t s = 0; s < series.size(); ++s) {
      std::ostringstream path;
      bool first = true;
      for (const ScalingPoint& p : series[s].points) {
        path << (first ? "M" : " L") << x_of(static_cast<double>(p.cells)) << ","
             << y_of(panel.value(p));
        first = false;
      }
      out << "<path d=\"" << path.str() << "\" fill=\"none\" stroke=\"" << palette[s % 10]
          << "\" stroke-width=\"2\"/>\n";
      for (const ScalingPoint& p : series[s].points) {
        out << "<circle cx=\"" << x_of(static_cast<double>(p.cells)) << "\" cy=\""
            << y_of(panel.value(p)) << "\" r=\"3.5\" fill=\"" << palette[s % 10] << "\"><title>"
            << escaped(series[s].name) << ", " << p.cells << " cells: " << p.solved << "/" << p.runs
            << " solved</title></circle>\n";
      }
    }
    out << "</g>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace flax::harness
