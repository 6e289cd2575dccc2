#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "bench/test_util.hpp"
#include "flax/bench.hpp"
#include "flax/errors.hpp"

namespace flax::bench {
namespace {

using testing::make_row;
using testing::ScratchDir;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

Row full_row() {
  Row row = make_row("10x10_easy", "mazenamo_problem_3.pddl", "ploi+comp", 2, 5, true, 1.25);
  row.plan_length = 17;
  row.plan_cost = 17;
  row.objects_total = 412;
  row.steps = {{"ploi", 40, 0.81, 0.2, 0.05, "unsolvable"},
               {"complement", 55, std::nullopt, 0.9, std::nullopt, "solved"}};
  row.peak_memory_kb = 51234;
  row.exit_code = 0;
  row.harness_overhead_s = 0.004;
  row.cpu_s = 1.1;
  row.model = "models/m2.json";
  row.error = "tab\there \"quoted\" \xff invalid utf-8";
  return row;
}

TEST(Rows, JsonRoundTripKeepsEveryField) {
  Row row = full_row();
  std::string line = row_to_json(row);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  Row back = row_from_json(line, "x");
  EXPECT_EQ(back.key(), row.key());
  EXPECT_EQ(back.budget, row.budget);
  EXPECT_EQ(back.status, row.status);
  EXPECT_EQ(back.solved, row.solved);
  EXPECT_EQ(back.time_s, row.time_s);
  EXPECT_EQ(back.planner_time_s, row.planner_time_s);
  EXPECT_EQ(back.plan_length, 17);
  EXPECT_EQ(back.plan_cost, 17);
  EXPECT_EQ(back.objects_total, 412);
  ASSERT_EQ(back.steps.size(), 2u);
  EXPECT_EQ(back.steps[0].step, "ploi");
  EXPECT_EQ(back.steps[0].objects, 40);
  EXPECT_EQ(back.steps[0].threshold, 0.81);
  EXPECT_EQ(back.steps[1].threshold, std::nullopt);
  EXPECT_EQ(back.steps[0].ground_seconds, 0.05);
  EXPECT_EQ(back.steps[1].ground_seconds, std::nullopt);
  EXPECT_EQ(back.steps[1].status, "solved");
  EXPECT_EQ(back.peak_memory_kb, 51234);
  EXPECT_EQ(back.exit_code, 0);
  EXPECT_EQ(back.harness_overhead_s, 0.004);
  EXPECT_EQ(back.cpu_s, 1.1);
  EXPECT_EQ(back.model, "models/m2.json");
  // Invalid UTF-8 from a child's stderr is replaced, not a reason to lose the row.
  EXPECT_EQ(back.error, "tab\there \"quoted\" \xEF\xBF\xBD invalid utf-8");
  // Serialising the parsed row gives the same line.
  Row clean = row;
  clean.error = "plain";
  EXPECT_EQ(row_to_json(row_from_json(row_to_json(clean), "x")), row_to_json(clean));
}

TEST(Rows, BadRowsNameTheirPlace) {
  try {
    row_from_json(R"({"suite":"s","task":"t","method":"m","seed":0})", "results.jsonl:7");
    FAIL();
  } catch (const FlaxError& e) {
    EXPECT_NE(std::string(e.what()).find("results.jsonl:7"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("budget"), std::string::npos) << e.what();
  }
  EXPECT_THROW(row_from_json("{not json", "f:1"), FlaxError);
  EXPECT_THROW(row_from_json("[1,2]", "f:1"), FlaxError);
  EXPECT_THROW(row_from_json(R"({"suite":1})", "f:1"), FlaxError);
}

TEST(ResultsFile, WriterAppendsOneLinePerRowAndReaderReadsThemBack) {
  ScratchDir dir;
  std::string path = dir.file("r.jsonl");
  {
    ResultsWriter writer(path);
    writer.append(full_row());
    writer.append(make_row("s", "p2", "pure", 0, 5, false, 5));
  }
  {
    ResultsWriter writer(path);  // reopening appends
    writer.append(make_row("s", "p3", "pure", 0, 5, true, 1));
  }
  ResultsFile file = read_results(path);
  EXPECT_TRUE(file.warnings.empty());
  EXPECT_FALSE(file.truncated_tail);
  ASSERT_EQ(file.rows.size(), 3u);
  EXPECT_EQ(file.rows[0].key(), full_row().key());
  EXPECT_EQ(file.rows[2].task, "p3");
  EXPECT_EQ(file.good_bytes, static_cast<int64_t>(slurp(path).size()));
}

TEST(ResultsFile, MissingFileIsEmpty) {
  ResultsFile file = read_results("/nonexistent/flax/results.jsonl");
  EXPECT_TRUE(file.rows.empty());
  EXPECT_TRUE(file.warnings.empty());
}

TEST(ResultsFile, TruncatedLastLineIsIgnoredAndCutByTheNextWriter) {
  ScratchDir dir;
  std::string path = dir.file("r.jsonl");
  std::string first = row_to_json(make_row("s", "p1", "pure", 0, 5, true, 1)) + "\n";
  std::string second = row_to_json(make_row("s", "p2", "pure", 0, 5, true, 2));
  dir.write("r.jsonl", first + second.substr(0, second.size() / 2));
  ResultsFile file = read_results(path);
  EXPECT_TRUE(file.truncated_tail);
  ASSERT_EQ(file.rows.size(), 1u);
  EXPECT_EQ(file.good_bytes, static_cast<int64_t>(first.size()));
  ASSERT_EQ(file.warnings.size(), 1u);
  EXPECT_NE(file.warnings[0].find("r.jsonl:2"), std::string::npos) << file.warnings[0];
  {
    ResultsWriter writer(path);
    writer.append(make_row("s", "p2", "pure", 0, 5, true, 2));
  }
  EXPECT_EQ(slurp(path), first + second + "\n");
}

TEST(ResultsFile, GarbledMiddleLineIsSkippedWithItsLineNumber) {
  ScratchDir dir;
  std::string good = row_to_json(make_row("s", "p1", "pure", 0, 5, true, 1)) + "\n";
  dir.write("r.jsonl", good + "{\"suite\": garbage}\n\n" + good);
  ResultsFile file = read_results(dir.file("r.jsonl"));
  EXPECT_EQ(file.rows.size(), 2u);
  ASSERT_EQ(file.warnings.size(), 1u);
  EXPECT_NE(file.warnings[0].find("r.jsonl:2"), std::string::npos) << file.warnings[0];
  EXPECT_FALSE(file.truncated_tail);
}

}  // namespace
}  // namespace flax::bench
