// flax report --scaling: series by suite size, medians, growth exponents, the chart.
#include <gtest/gtest.h>

#include <cmath>

#include "flax/harness.hpp"
#include "harness/test_util.hpp"

namespace flax::harness {
namespace {

using testing::make_row;

Row sized(const std::string& suite, const std::string& task, bool solved, double cpu_s,
          int64_t peak_kb) {
  Row row = make_row(suite, task, "flax", 0, 60, solved, cpu_s * 2);
  row.cpu_s = cpu_s;
  row.peak_memory_kb = peak_kb;
  return row;
}

TEST(Scaling, SeriesBySuiteSizeWithMediansAndExponents) {
  std::vector<Row> rows;
  // 10x10: CPU 1, 2, 3 (median 2); 20x20 (4x the cells): CPU 16 twice, 40 (median 16), so the
  // slope of log CPU against log cells is log(8)/log(4) = 1.5. Memory: 10 MB then 40 MB: k = 1.
  rows.push_back(sized("10x10", "a", true, 1, 10 * 1024));
  rows.push_back(sized("10x10", "b", true, 2, 10 * 1024));
  rows.push_back(sized("10x10", "c", false, 3, 10 * 1024));
  rows.push_back(sized("20x20", "a", true, 16, 40 * 1024));
  rows.push_back(sized("20x20", "b", false, 16, 40 * 1024));
  rows.push_back(sized("20x20", "c", true, 40, 80 * 1024));
  rows.push_back(sized("20x20-full", "a", false, 60, 900 * 1024));
  rows.push_back(sized("mixed", "a", true, 1, 1));  // no size: left out
  const std::vector<ScalingSeries> series = scaling_series(rows);
  ASSERT_EQ(series.size(), 2u);
  EXPECT_EQ(series[0].name, "flax");
  ASSERT_EQ(series[0].points.size(), 2u);
  EXPECT_EQ(series[0].points[0].cells, 100);
  EXPECT_EQ(series[0].points[0].runs, 3);
  EXPECT_EQ(series[0].points[0].solved, 2);
  EXPECT_DOUBLE_EQ(series[0].points[0].median_cpu_s, 2);
  EXPECT_DOUBLE_EQ(series[0].points[0].median_time_s, 4);
  EXPECT_EQ(series[0].points[1].cells, 400);
  EXPECT_DOUBLE_EQ(series[0].points[1].median_cpu_s, 16);
  EXPECT_DOUBLE_EQ(series[0].points[1].median_peak_mb, 40);
  EXPECT_DOUBLE_EQ(series[0].points[1].max_peak_mb, 80);
  ASSERT_TRUE(series[0].cpu_exponent.has_value());
  EXPECT_NEAR(*series[0].cpu_exponent, 1.5, 1e-9);
  ASSERT_TRUE(series[0].memory_exponent.has_value());
  EXPECT_NEAR(*series[0].memory_exponent, 1.0, 1e-9);
  EXPECT_EQ(series[1].name, "flax full");
  EXPECT_FALSE(series[1].cpu_exponent.has_value());  // one size only

  const std::string md = render_scaling_markdown(series);
  EXPECT_NE(md.find("| flax | 400 | 3 | 2 | 0.67 | 32.00 | 16.00 | 40 | 80 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("- flax: CPU time k = 1.50, peak memory k = 1.00"), std::string::npos) << md;
  const std::string svg = render_scaling_svg(series);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("flax full, 400 cells: 0/1 solved"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(Scaling, NoSizedSuiteGivesNoSeries) {
  EXPECT_TRUE(scaling_series({make_row("easy", "a", "flax", 0, 5, true, 1)}).empty());
}

}  // namespace
}  // namespace flax::harness
