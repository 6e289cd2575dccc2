// Suites of generated tasks sorted into levels by planner time (flax/domains.hpp).
#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <ostream>
#include <string>

#include "flax/domains.hpp"
#include "flax/errors.hpp"
#include "flax/methods.hpp"
#include "flax/pddl.hpp"
#include "flax/training.hpp"

namespace flax::domains {

namespace fs = std::filesystem;

const std::vector<std::string>& generated_domains() {
  static const std::vector<std::string> names = {"sokomindplus", "difficultlogistics"};
  return names;
}

uint64_t task_seed(uint64_t suite_seed, uint64_t index) {
  uint64_t z = suite_seed * 0x9e3779b97f4a7c15ULL + index + 1;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

namespace {

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw FlaxError(ExitCode::kBadInput, path.string() + ": cannot write");
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.good() && !in.eof()) throw FlaxError(ExitCode::kBadInput, path + ": cannot read");
  return text;
}

}  // namespace

SuiteSummary build_suite(const SuiteOptions& options, std::ostream* progress) {
  const std::string& domain_name = options.domain;
  if (domain_name != "sokomindplus" && domain_name != "difficultlogistics") {
    throw FlaxError(ExitCode::kUsage,
                    fmt::format("--domain {}: expected sokomindplus or difficultlogistics "
                                "(MazeNamo has `flax mazenamo generate`)",
                                domain_name));
  }
  if (options.out_dir.empty()) throw FlaxError(ExitCode::kUsage, "--out DIR is required");
  if (options.count < 1) throw FlaxError(ExitCode::kUsage, "--count must be at least 1");
  const auto& t = options.thresholds;
  if (!(t[0] > 0 && t[0] <= t[1] && t[1] <= t[2] && t[2] <= options.cap_seconds)) {
    throw FlaxError(ExitCode::kUsage,
                    fmt::format("--thresholds {},{},{} and --cap {}: expected 0 < t0 <= t1 <= t2 "
                                "<= cap",
                                t[0], t[1], t[2], options.cap_seconds));
  }
  const auto domain_file = find_data_file("domains/" + domain_name + ".pddl");
  if (!domain_file) {
    throw FlaxError(
        ExitCode::kBadInput,
        fmt::format("the shipped domain file data/domains/{}.pddl was not found", domain_name));
  }
  const std::string domain_text = read_text(*domain_file);
  const auto domain = parse_domain(domain_text, *domain_file);
  const fs::path out(options.out_dir);
  std::error_code error;
  fs::create_directories(out, error);
  if (error) {
    throw FlaxError(ExitCode::kBadInput,
                    options.out_dir + ": cannot create the output folder: " + error.message());
  }
  write_file(out / "domain.pddl", domain_text);
  std::ofstream manifest(out / "manifest.tsv", std::ios::binary);
  manifest << "index\tseed\tverdict\tseconds\tplan_length\n";

  SuiteSummary summary;
  const auto start = std::chrono::steady_clock::now();
  for (int64_t i = 0; i < options.count; ++i) {
    const uint64_t seed = task_seed(options.seed, static_cast<uint64_t>(i));
    const std::string name = fmt::format("{}_problem_{}", domain_name, i);
    std::optional<std::string> dead_end;
    std::string text;
    if (domain_name == "sokomindplus") {
      const SokoGrid grid = generate_sokomindplus(options.soko, seed);
      if (options.solve) dead_end = sokomindplus_dead_end(grid);
      text = sokomindplus_problem_text(grid, name);
    } else {
      text = generate_difficultlogistics(options.logistics, seed, name);
    }
    ++summary.tried;
    std::string verdict = "generated";
    double seconds = 0;
    int64_t plan_length = -1;
    std::string plan_text;
    if (dead_end) {
      // Proved unsolvable without a search (sokomindplus_dead_end): dropped as the planner's
      // proofs are; the manifest says so and the progress line says why.
      verdict = "unsolved";
      ++summary.unsolved;
    } else if (options.solve) {
      const LiftedTask task = parse_problem(text, name + ".pddl", domain);
      const training::SolveRun run =
          training::solve_for_dataset(task, options.engine, options.cap_seconds, 0);
      seconds = run.seconds;
      plan_length = run.plan_length;
      plan_text = run.plan_text;
      if (run.status == "solved") {
        int level = 0;
        while (level < 3 && seconds >= t[level]) ++level;
        const int64_t quota = options.quota[level];
        if (quota >= 0 && summary.kept[level] >= quota) {
          verdict = "over-quota";
          ++summary.over_quota;
        } else {
          verdict = kSuiteLevels[level];
          ++summary.kept[level];
        }
      } else {
        verdict = run.status;
        ++(run.status == "too-hard" ? summary.too_hard : summary.unsolved);
      }
    } else {
      ++summary.generated;
    }
    if (verdict == "generated" || verdict == "easy" || verdict == "medium" || verdict == "hard" ||
        verdict == "expert" || (verdict == "too-hard" && options.keep_too_hard)) {
      const fs::path dir = out / verdict;
      // Each level is a suite of its own for `flax bench` (every .pddl but domain.pddl a task).
      if (!fs::exists(dir / "domain.pddl")) {
        fs::create_directories(dir, error);
        if (error) {
          throw FlaxError(ExitCode::kBadInput,
                          dir.string() + ": cannot create: " + error.message());
        }
        write_file(dir / "domain.pddl", domain_text);
      }
      write_file(dir / (name + ".pddl"), text);
      if (!plan_text.empty()) write_file(dir / (name + ".plan"), plan_text);
    }
    manifest << fmt::format("{}\t{}\t{}\t{:.3f}\t{}\n", i, seed, verdict, seconds, plan_length);
    manifest.flush();
    if (progress && !options.quiet) {
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double eta =
          elapsed / static_cast<double>(i + 1) * static_cast<double>(options.count - i - 1);
      *progress << fmt::format("task {}/{} {}: {} ({:.2f} s{}); kept {}/{}/{}/{}; ETA {:.0f} s\n",
                               i + 1, options.count, name, verdict, seconds,
                               dead_end ? "; " + *dead_end : std::string(), summary.kept[0],
                               summary.kept[1], summary.kept[2], summary.kept[3], eta);
    }
    bool all_full = true;
    for (int level = 0; level < 4; ++level) {
      if (options.quota[level] < 0 || summary.kept[level] < options.quota[level]) all_full = false;
    }
    if (options.solve && all_full) break;
  }
  return summary;
}

}  // namespace flax::domains
