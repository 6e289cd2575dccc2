// The random maze generator and its RNG (docs/mazenamo.md, "Generator").
#include <fstream>
#include <sstream>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "mazenamo/internal.hpp"

namespace flax::mazenamo {

namespace {

uint64_t splitmix64(uint64_t* state) {
  uint64_t z = (*state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

uint64_t rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

constexpr int kMillion = 1000000;

}  // namespace

Rng::Rng(uint64_t seed) {
  uint64_t s = seed;
  for (uint64_t& word : state_) word = splitmix64(&s);
}

uint64_t Rng::next() {
  uint64_t result = rotl(state_[1] * 5, 7) * 9;
  uint64_t t = state_[1] << 17;
  state_[2] ^= state_[0];
  state_[3] ^= state_[1];
  state_[1] ^= state_[2];
  state_[0] ^= state_[3];
  state_[2] ^= t;
  state_[3] = rotl(state_[3], 45);
  return result;
}

uint64_t Rng::below(uint64_t bound) {
  // Reject the last (2^64 mod bound) values so every residue is equally likely.
  uint64_t threshold = (0 - bound) % bound;  // == 2^64 mod bound
  for (;;) {
    uint64_t x = next();
    if (x >= threshold) return x % bound;
  }
}

uint64_t maze_seed(uint64_t dataset_seed, uint64_t index) {
  uint64_t s = dataset_seed ^ splitmix64(&index);
  return splitmix64(&s);
}

Map generate(const GeneratorOptions& options, uint64_t seed) {
  if (options.size < 3 || options.size > 1000) {
    throw FlaxError(ExitCode::kUsage, "maze size must be between 3 and 1000, got " +
                                          std::to_string(options.size));
  }
  int64_t total = int64_t{options.wall_ppm} + options.heavy_ppm + options.light_ppm;
  if (options.wall_ppm < 0 || options.heavy_ppm < 0 || options.light_ppm < 0 || total > kMillion) {
    throw FlaxError(ExitCode::kUsage, "cell probabilities must be non-negative and sum to at most 1");
  }
  const int n = options.size;
  Rng rng(seed);
  Map map;
  map.size = n;
  map.cells.assign(static_cast<size_t>(n) * n, Terrain::kWall);
  std::vector<int> floor;
  floor.reserve(map.cells.size());
  for (int attempt = 0;; ++attempt) {
    floor.clear();
    for (int row = 1; row < n - 1; ++row) {
      for (int col = 1; col < n - 1; ++col) {
        int64_t draw = static_cast<int64_t>(rng.below(kMillion));
        Terrain terrain = Terrain::kFloor;
        if (draw < options.wall_ppm) {
          terrain = Terrain::kWall;
        } else if (draw < int64_t{options.wall_ppm} + options.heavy_ppm) {
          terrain = Terrain::kHeavy;
        } else if (draw < total) {
          terrain = Terrain::kLight;
        }
        int cell = map.index(row, col);
        map.cells[cell] = terrain;
        if (terrain == Terrain::kFloor) floor.push_back(cell);
      }
    }
    if (floor.size() >= 2) break;
    if (attempt > 10000) {
      throw FlaxError(ExitCode::kUsage, "cell probabilities leave no room for robot and goal");
    }
  }
  size_t robot_slot = rng.below(floor.size());
  map.robot = floor[robot_slot];
  map.heading = static_cast<Heading>(rng.below(4));
  // The goal is uniform over the other floor cells: draw among size-1 and skip the robot's slot.
  size_t goal_slot = rng.below(floor.size() - 1);
  if (goal_slot >= robot_slot) ++goal_slot;
  map.goal = floor[goal_slot];
  return map;
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FlaxError(ExitCode::kBadInput, path + ": cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw FlaxError(ExitCode::kBadInput, path + ": cannot read file");
  return buffer.str();
}

void write_text_file(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw FlaxError(ExitCode::kBadInput, path + ": cannot create file");
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  out.close();
  if (!out) throw FlaxError(ExitCode::kBadInput, path + ": cannot write file");
}

}  // namespace flax::mazenamo
