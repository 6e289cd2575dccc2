// docs/exit-codes.md against the binary: every code the per-subcommand table lists is provoked
// here and comes out of `flax`, and every code provoked here is listed. The codes of the first
// table must be those of include/flax/errors.hpp.
#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "flax/errors.hpp"

namespace flax::testing_cli {
namespace {

// "| `flax plan DOMAIN PROBLEM` | 0, 2, 11 | ..." -> {"plan": {0, 2, 11}}, for the table under
// "## Per subcommand"; the code table under "# Exit codes" ("| 11 | `kUnsolvable` | ...") ->
// {"": codes}. Parsed by hand: g++ 12 warns falsely inside std::regex in sanitizer builds.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  if (line.size() < 2 || line[0] != '|') return out;
  size_t start = 1;
  for (size_t bar = 1; bar < line.size(); ++bar) {
    if (line[bar] != '|' || line[bar - 1] == '\\') continue;  // "\|" is a bar inside a cell
    std::string cell = line.substr(start, bar - start);
    start = bar + 1;
    const size_t first = cell.find_first_not_of(' ');
    const size_t last = cell.find_last_not_of(' ');
    out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  return out;
}

// "0, 2, 11" -> {0, 2, 11}; nullopt unless the text is exactly such a list.
std::optional<std::set<int>> code_list(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789, ") != std::string::npos) {
    return std::nullopt;
  }
  std::set<int> codes;
  std::istringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    if (item.find_first_of("0123456789") == std::string::npos) return std::nullopt;
    codes.insert(std::stoi(item));
  }
  return codes;
}

std::map<std::string, std::set<int>> documented_codes() {
  std::istringstream doc(slurp(source("docs/exit-codes.md")));
  std::map<std::string, std::set<int>> codes;
  std::string section, line;
  while (std::getline(doc, line)) {
    if (line.rfind("## ", 0) == 0) section = line;
    const std::vector<std::string> row = cells(line);
    if (row.size() < 2) continue;
    if (section == "## Per subcommand" && row[0].rfind("`flax ", 0) == 0) {
      // "`flax plan DOMAIN PROBLEM`" -> "plan": the lower-case word after "flax ".
      size_t end = 6;
      while (end < row[0].size() && row[0][end] >= 'a' && row[0][end] <= 'z') ++end;
      const std::optional<std::set<int>> listed = code_list(row[1]);
      if (end > 6 && listed) codes[row[0].substr(6, end - 6)].insert(listed->begin(), listed->end());
    } else if (section.empty() && row[1].rfind("`k", 0) == 0) {
      const std::optional<std::set<int>> listed = code_list(row[0]);
      if (listed && listed->size() == 1) codes[""].insert(*listed->begin());
    }
  }
  return codes;
}

const char* kDomain = R"((define (domain corridor)
  (:requirements :strips :typing)
  (:types cell)
  (:predicates (at ?c - cell) (next ?a ?b - cell))
  (:action step :parameters (?a ?b - cell)
    :precondition (and (at ?a) (next ?a ?b))
    :effect (and (at ?b) (not (at ?a)))))
)";
std::string problem(const std::string& start, const std::string& goal) {
  return "(define (problem p) (:domain corridor) (:objects c0 c1 c2 c3 - cell)\n"
         " (:init (at " + start + ") (next c0 c1) (next c1 c2) (next c2 c3))\n"
         " (:goal (at " + goal + ")))\n";
}
const char* kUnsupportedDomain = R"((define (domain cond)
  (:requirements :strips :conditional-effects)
  (:predicates (a) (b))
  (:action go :parameters () :precondition (a) :effect (when (a) (b))))
)";

using ExitCodes = CliTest;

TEST_F(ExitCodes, DocumentedCodesAreTheEnum) {
  const std::set<int> enum_codes = {
      static_cast<int>(ExitCode::kPlanFound),   static_cast<int>(ExitCode::kInvalidPlan),
      static_cast<int>(ExitCode::kUsage),       static_cast<int>(ExitCode::kUnsolvable),
      static_cast<int>(ExitCode::kSearchExhausted), static_cast<int>(ExitCode::kOutOfMemory),
      static_cast<int>(ExitCode::kOutOfTime),   static_cast<int>(ExitCode::kBadInput),
      static_cast<int>(ExitCode::kUnsupported), static_cast<int>(ExitCode::kInternal),
      static_cast<int>(ExitCode::kIncomplete),  static_cast<int>(ExitCode::kScheduler)};
  EXPECT_EQ(documented_codes()[""], enum_codes);
}

TEST_F(ExitCodes, EveryDocumentedCodeComesOutOfTheBinary) {
  const std::string d = quote(write("d.pddl", kDomain));
  const std::string p = quote(write("p.pddl", problem("c0", "c3")));
  const std::string backwards = quote(write("b.pddl", problem("c2", "c0")));
  const std::string u = quote(write("u.pddl", kUnsupportedDomain));
  const std::string up = quote(write("up.pddl", "(define (problem q) (:domain cond) (:init (a)) "
                                                "(:goal (b)))"));
  const std::string missing = quote(path("missing.pddl"));
  const std::string good_plan =
      quote(write("good.plan", "(step c0 c1)\n(step c1 c2)\n(step c2 c3)\n"));
  const std::string bad_plan = quote(write("bad.plan", "(step c1 c2)\n"));
  const std::string maze = quote(source("data/examples/mazenamo_10x10.pddl"));
  const std::string maze_domain = quote(source("data/domains/mazenamo.pddl"));
  const std::string big_maze = quote(source("data/examples/mazenamo_15x15.pddl"));
  const std::string scene = quote(source("data/examples/scene_aisle.json"));
  const std::string warehouse = quote(source("data/examples/scene_warehouse.json"));
  // The goal inside a closed vault of walls: no packing can reach it.
  const std::string vault = quote(write("vault.json", R"({
    "format": "flax-scene", "version": 1, "name": "vault", "unit": 1.0,
    "bounds": {"min": [0, 0], "max": [8, 5]},
    "fixed": [
      {"id": "vault_w", "kind": "wall", "center": [4.5, 2.5], "size": [0.2, 3.2]},
      {"id": "vault_e", "kind": "wall", "center": [7.5, 2.5], "size": [0.2, 3.2]},
      {"id": "vault_s", "kind": "wall", "center": [6, 1], "size": [3.2, 0.2]},
      {"id": "vault_n", "kind": "wall", "center": [6, 4], "size": [3.2, 0.2]}],
    "movable": [],
    "robot": {"pose": [1, 1, 0], "footprint": [0.6, 0.6]},
    "goal": {"point": [6, 2.5]}})"));
  const std::string bad_scene =
      quote(write("bad_scene.json", R"({"format": "flax-scene", "version": 7})"));
  const std::string maze_bad_plan = quote(write("maze_bad.plan", "(moveforwardwhenup r p11 p1)\n"));
  const std::string bad_map = quote(write("bad.map", "###\n#?G\n#>#\n"));
  std::filesystem::create_directories(path("suite"));
  write("suite/domain.pddl", kDomain);
  write("suite/p1.pddl", problem("c0", "c3"));
  std::filesystem::create_directories(path("problems"));
  write("problems/p1.pddl", problem("c0", "c3"));
  const std::string suite = " --suite " + quote(path("suite")) + " --method pure --time-limit 5 "
                            "--no-progress --out ";
  // A planner that claims a plan the harness's validator refuses; one that runs until stopped.
  write("liar.sh", "printf '{\"status\":\"solved\",\"total_seconds\":0.1}' > \"$1\"\n"
                   "printf '(step c1 c2)\\n' > \"$2\"\n");
  write("sleeper.sh", "sleep 20\n");
  const std::string liar = " --planner-command " + quote("/bin/sh " + path("liar.sh") +
                                                         " {stats} {plan}");
  const std::string sleeper = " --planner-command " + quote("/bin/sh " + path("sleeper.sh"));
  const std::string garbled = quote(write("garbled.jsonl", "{\"suite\": 1}\n"));

  struct Case {
    std::string subcommand;
    int code;
    std::string args;  // after "flax"; may be a shell snippet using $FLAX
  };
  const std::vector<Case> cases = {
      {"validate", 0, "validate " + d + " " + p + " " + good_plan},
      {"validate", 1, "validate " + d + " " + p + " " + bad_plan},
      {"validate", 2, "validate " + d + " " + p},
      {"validate", 33, "validate " + d + " " + missing + " " + good_plan},
      {"validate", 34, "validate " + u + " " + up + " " + good_plan},
      {"plan", 0, "plan " + d + " " + p},
      {"plan", 2, "plan " + d + " " + p + " --time-limit soon"},
      {"plan", 11, "plan " + d + " " + backwards},
      {"plan", 12, "plan " + d + " " + p + " --node-limit 1 --search astar-blind"},
      {"plan", 22, "plan " + d + " " + p + " --memory-limit 1M"},
      {"plan", 23, "plan " + maze_domain + " " + big_maze + " --method pure --time-limit 0.001"},
      {"plan", 33, "plan " + d + " " + missing},
      {"plan", 34, "plan " + u + " " + up},
      {"score", 0, "score " + maze_domain + " " + maze},
      {"score", 2, "score " + maze_domain},
      {"score", 33, "score " + maze_domain + " " + missing},
      {"score", 34, "score " + u + " " + up},
      {"train", 0, "train --domain " + d + " --problems " + quote(path("problems")) +
                       " --out " + quote(path("m.json")) + " --epochs 2 --no-label-cache -q"},
      {"train", 2, "train --domain " + d + " --problems " + quote(path("problems")) +
                       " --epochs many"},
      {"train", 23, "train --domain " + maze_domain + " --problems " + big_maze + " --out " +
                        quote(path("m2.json")) + " --time-cap 0.001 --no-label-cache -q"},
      {"train", 3, "train --domain " + d + " --problems " + quote(path("problems")) +
                       " --labels-only --slurm --out " + quote(path("labels")) + "; " +
                       quote(FLAX_BINARY) + " train --collect " + quote(path("labels"))},
      {"train", 36, "train --domain " + d + " --problems " + quote(path("problems")) +
                        " --labels-only --slurm --out " + quote(path("labels36")) + "; PATH=" +
                        "/nonexistent " + quote(FLAX_BINARY) + " train --collect " +
                        quote(path("labels36")) + " --resume"},
      {"train", 33, "train --domain " + d + " --problems " + quote(path("nothing")) + " --out " +
                        quote(path("m3.json"))},
      {"train", 34, "train --domain " + u + " --problems " + up + " --out " +
                        quote(path("m4.json")) + " --no-label-cache -q"},
      {"render", 0, "render " + maze + " --out " + quote(path("x.png"))},
      {"render", 1, "render " + maze + " --plan " + maze_bad_plan + " --out " +
                        quote(path("y.png"))},
      {"render", 2, "render " + maze + " --out " + quote(path("x.png")) + " --cell big"},
      {"render", 33, "render " + bad_map + " --out " + quote(path("z.png"))},
      {"generate", 0, "generate --domain difficultlogistics --count 1 --seed 0 --no-solve --out " +
                          quote(path("g0"))},
      {"generate", 2, "generate --domain blocks --count 1 --seed 0 --out " + quote(path("g2"))},
      {"generate", 33, "generate --domain sokomindplus --count 1 --seed 0 --no-solve --out " +
                           quote(path("good.plan") + "/below")},
      {"mazenamo", 0, "mazenamo show " + maze},
      {"mazenamo", 2, "mazenamo convert " + maze + " --out " + quote(path("t.bmp"))},
      {"mazenamo", 33, "mazenamo show " + bad_map},
      {"bench", 0, "bench" + suite + quote(path("r0.jsonl")) + " --dry-run"},
      // A sweep written for Slurm and collected before any array task ran: all of it missing.
      {"bench", 3, "bench" + suite + quote(path("sweep")) + " --slurm --array-size 2; " +
                       quote(FLAX_BINARY) + " bench --collect " + quote(path("sweep"))},
      // No sbatch to submit with.
      {"bench", 36, "bench --help >/dev/null; PATH=/nonexistent " + quote(FLAX_BINARY) +
                        " bench" + suite + quote(path("sweep36")) + " --slurm --array-size 1 "
                        "--submit"},
      {"bench", 1, "bench" + suite + quote(path("r1.jsonl")) + liar},
      {"bench", 2, "bench" + suite + quote(path("r2.jsonl")) + " --jobs 0"},
      {"bench", 33, "bench --suite " + quote(path("no-suite")) + " --method pure --out " +
                        quote(path("r3.jsonl"))},
      // Interrupted (SIGINT or SIGTERM): the rows done so far stay, the run can be resumed.
      {"bench", 130, "bench" + suite + quote(path("r4.jsonl")) + sleeper + " & pid=$!; sleep 2; "
                     "kill -TERM $pid; wait $pid"},
      {"scene", 0, "scene plan " + scene + " --out " + quote(path("skills.json"))},
      {"scene", 2, "scene plan " + scene + " --out " + quote(path("s2.json")) +
                       " --max-packings 0"},
      {"scene", 11, "scene plan " + vault + " --out " + quote(path("s11.json")) +
                        " --max-packings 2"},
      {"scene", 23, "scene plan " + warehouse + " --out " + quote(path("s23.json")) +
                        " --method pure --time-limit 0.001"},
      {"scene", 33, "scene abstract " + bad_scene + " --out " + quote(path("s33.pddl"))},
      {"report", 0, "report " + quote(path("r1.jsonl"))},
      {"report", 2, "report " + quote(path("r1.jsonl")) + " --format xml"},
      {"report", 33, "report " + garbled},
  };

  std::map<std::string, std::set<int>> documented = documented_codes();
  documented.erase("");
  std::map<std::string, std::set<int>> provoked;
  for (const Case& c : cases) {
    const Result run = flax(c.args);
    EXPECT_EQ(run.code, c.code) << "flax " << c.args << "\n" << run.err;
    if (c.code != 0) {
      EXPECT_FALSE(run.err.empty() && run.out.empty()) << "a failure says why: flax " << c.args;
    }
    provoked[c.subcommand].insert(c.code);
  }
  EXPECT_EQ(provoked, documented)
      << "docs/exit-codes.md's per-subcommand table and the codes provoked here differ";
}

}  // namespace
}  // namespace flax::testing_cli
