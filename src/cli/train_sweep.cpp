// `flax train --labels-only --slurm`: the optimal-plan labels of a training set as a Slurm job
// array. Array task i labels problems i, i+N, ... into the shared label cache; `--collect DIR`
// checks that every problem has a usable cache entry, and `flax train` then trains from it.
#include <filesystem>
#include <fstream>
#include <limits>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/sweep_commands.hpp"
#include "flax/pddl.hpp"

namespace flax::cli {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;

namespace {

constexpr const char* kLabelSweepFile = "label-sweep.json";
constexpr int kLabelSweepVersion = 1;

struct LabelSweep {
  std::string id;
  int array_size = 1;
  std::string domain;
  std::vector<std::string> problems;
  training::LabelOptions labels;
};

ordered_json body_of(const LabelSweep& sweep) {
  return ordered_json{{"array_size", sweep.array_size},
                      {"domain", sweep.domain},
                      {"problems", sweep.problems},
                      {"engine", sweep.labels.engine},
                      {"time_cap_seconds", sweep.labels.time_cap_seconds},
                      {"cache_dir", sweep.labels.cache_dir}};
}

std::string job_name(const LabelSweep& sweep) { return "flax-labels-" + sweep.id; }

LabelSweep read_label_sweep(const std::string& dir) {
  const std::string path = (fs::path(dir) / kLabelSweepFile).string();
  std::ifstream in(path);
  if (!in) {
    throw FlaxError(ExitCode::kBadInput,
                    path + ": cannot read (not a folder of flax train --labels-only --slurm?)");
  }
  LabelSweep sweep;
  std::string field = "$";
  try {
    const json j = json::parse(in);
    auto get = [&](const char* name) -> const json& {
      field = std::string("$.") + name;
      return j.at(name);
    };
    // Integers only: a float such as 1e30 would make get<int>() undefined.
    auto get_int = [&](const char* name) -> int {
      const json& value = get(name);
      if (!value.is_number_integer() || value.get<int64_t>() < 0 ||
          value.get<int64_t>() > std::numeric_limits<int>::max()) {
        throw FlaxError(ExitCode::kBadInput,
                        path + ": " + field + ": expected a non-negative integer");
      }
      return static_cast<int>(value.get<int64_t>());
    };
    if (get("format").get<std::string>() != "flax-label-sweep" ||
        get_int("version") != kLabelSweepVersion) {
      throw FlaxError(ExitCode::kBadInput, path + ": not a version " +
                                               std::to_string(kLabelSweepVersion) +
                                               " label sweep");
    }
    sweep.id = get("id").get<std::string>();
    sweep.array_size = get_int("array_size");
    sweep.domain = get("domain").get<std::string>();
    sweep.problems = get("problems").get<std::vector<std::string>>();
    sweep.labels.engine = get("engine").get<std::string>();
    sweep.labels.time_cap_seconds = get("time_cap_seconds").get<double>();
    sweep.labels.cache_dir = get("cache_dir").get<std::string>();
  } catch (const json::exception& e) {
    throw FlaxError(ExitCode::kBadInput, path + ": " + field + ": missing or of the wrong type (" +
                                             e.what() + ")");
  }
  if (sweep.array_size < 1 || slurm::content_id(body_of(sweep).dump()) != sweep.id) {
    throw FlaxError(ExitCode::kBadInput,
                    path + ": $.id does not match the content (was it edited by hand?)");
  }
  return sweep;
}

}  // namespace

int write_label_sweep(const SlurmArgs& args, const LabelSweepInput& input) {
  LabelSweep sweep;
  const std::string dir = fs::absolute(input.dir).lexically_normal().string();
  sweep.domain = fs::absolute(input.domain).lexically_normal().string();
  for (const std::string& file : input.problems) {
    sweep.problems.push_back(fs::absolute(file).lexically_normal().string());
  }
  sweep.labels = input.labels;
  // A node's own ~/.cache is invisible to the others: the cache lives in the shared folder.
  sweep.labels.cache_dir = input.labels.cache_dir.empty()
                               ? (fs::path(dir) / "labels").string()
                               : fs::absolute(input.labels.cache_dir).lexically_normal().string();
  const int count = static_cast<int>(sweep.problems.size());
  sweep.array_size = args.array_size > 0 ? std::min(args.array_size, count)
                                         : std::max(1, (count + 49) / 50);
  sweep.id = slurm::content_id(body_of(sweep).dump());

  slurm::ArrayJob job = array_job(args, dir, job_name(sweep));  // refuses bad options first
  std::error_code ec;
  const fs::path manifest = fs::path(dir) / kLabelSweepFile;
  if (fs::exists(manifest, ec) && read_label_sweep(dir).id != sweep.id) {
    throw FlaxError(ExitCode::kUsage,
                    dir + " already holds another label sweep: choose a new folder");
  }
  for (const fs::path& sub : {fs::path(dir) / "logs", fs::path(sweep.labels.cache_dir)}) {
    fs::create_directories(sub, ec);
    if (ec) throw FlaxError(ExitCode::kBadInput, "cannot create " + sub.string() + ": " + ec.message());
  }
  ordered_json file{{"format", "flax-label-sweep"}, {"version", kLabelSweepVersion},
                    {"id", sweep.id}};
  const ordered_json body = body_of(sweep);
  for (auto it = body.begin(); it != body.end(); ++it) file[it.key()] = it.value();
  {
    std::ofstream out(manifest);
    out << file.dump(1) << "\n";
    if (!out) throw FlaxError(ExitCode::kBadInput, "cannot write " + manifest.string());
  }

  job.array_size = sweep.array_size;
  job.command = {self_executable(), "train", "--labels-only", "--sweep", dir, "--shard",
                 "{task}/" + std::to_string(sweep.array_size)};
  std::cerr << "flax train: label sweep " << sweep.id << " in " << dir << ": " << count
            << " problems, " << sweep.labels.engine << " within " << sweep.labels.time_cap_seconds
            << " s each, cache " << sweep.labels.cache_dir << "\n";
  return write_and_submit(args, job,
                          "task i labels problems i, i+" + std::to_string(sweep.array_size) +
                              ", ... into the cache",
                          "flax train --collect " + dir);
}

LabelShard label_shard(const std::string& dir, const std::string& shard) {
  const LabelSweep sweep = read_label_sweep(dir);
  if (shard.empty()) {
    throw FlaxError(ExitCode::kUsage, "flax train --sweep: give --shard i/" +
                                          std::to_string(sweep.array_size));
  }
  auto [index, count] = harness::parse_shard(shard);
  if (count != sweep.array_size) {
    throw FlaxError(ExitCode::kUsage, "flax train --sweep: --shard " + shard +
                                          ": the sweep has " + std::to_string(sweep.array_size) +
                                          " shards");
  }
  LabelShard mine;
  mine.domain = sweep.domain;
  mine.labels = sweep.labels;
  for (size_t i = static_cast<size_t>(index); i < sweep.problems.size();
       i += static_cast<size_t>(count)) {
    mine.files.push_back(sweep.problems[i]);
  }
  std::string note;
  const std::vector<int> cpus = slurm::allocated_cpus(&note);
  if (std::string why = slurm::pin_to(cpus); !why.empty()) note += "; cannot pin: " + why;
  mine.labels.threads = static_cast<int>(cpus.size());
  const slurm::HostInfo& host = slurm::this_host();
  std::cerr << "flax train: label shard " << index << "/" << count << " of sweep " << sweep.id
            << ": " << mine.files.size() << " problems on " << host.node << " ("
            << host.cpu_model << "), " << mine.labels.threads << " threads; " << note << "\n";
  return mine;
}

int collect_label_sweep(const std::string& dir, bool resume) {
  const LabelSweep sweep = read_label_sweep(dir);
  const std::string domain_text = read_file(sweep.domain);
  std::map<int, std::vector<std::string>> missing;
  std::map<std::string, int> statuses;
  for (size_t i = 0; i < sweep.problems.size(); ++i) {
    std::optional<training::LabelStatus> status;
    std::error_code ec;
    if (fs::is_regular_file(sweep.problems[i], ec)) {
      status = training::cached_label_status(domain_text, sweep.problems[i], sweep.labels);
    }
    if (status) {
      ++statuses[training::to_string(*status)];
    } else {
      missing[static_cast<int>(i % static_cast<size_t>(sweep.array_size))].push_back(
          sweep.problems[i]);
    }
  }
  std::cerr << "flax train: label sweep " << sweep.id << ": " << sweep.problems.size()
            << " problems in " << sweep.array_size << " shards:";
  for (const auto& [status, count] : statuses) std::cerr << " " << count << " " << status << ",";
  size_t absent = 0;
  for (const auto& [shard, files] : missing) absent += files.size();
  std::cerr << " " << absent << " missing\n";
  std::set<int> shards;
  for (const auto& [shard, files] : missing) {
    shards.insert(shard);
    std::cerr << "  shard " << shard << "/" << sweep.array_size << ": " << files.size()
              << " missing, first " << fs::path(files.front()).filename().string() << "\n";
  }
  if (shards.empty()) {
    std::cerr << "flax train: complete; train with: flax train --domain " << sweep.domain
              << " --problems ... --label-cache " << sweep.labels.cache_dir << " --time-cap "
              << sweep.labels.time_cap_seconds << " --out MODEL\n";
    return 0;
  }
  if (resume) {
    resubmit(dir, job_name(sweep), shards, "label shards");
  } else {
    std::cerr << "flax train: resubmit the shards missing labels (" << slurm::array_spec(shards)
              << ") with: flax train --collect " << dir << " --resume\n";
  }
  return static_cast<int>(ExitCode::kIncomplete);
}

}  // namespace flax::cli
