// DifficultLogistics: the generator (flax/domains.hpp), in the reference layout: objects
// pkgC_K, truckC_1, planeC, lC_K, cityC; one airport per city, the airports linked both ways;
// roads both ways along a random spanning tree of each city plus a few extra ones; packages in
// stacks; a locked hub in some cities, opened from a panel location by a key package.
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "domains/random.hpp"
#include "flax/domains.hpp"
#include "flax/errors.hpp"

namespace flax::domains {

namespace {

void check_options(const LogisticsOptions& o) {
  auto bad = [](const std::string& what) { throw FlaxError(ExitCode::kUsage, what); };
  if (o.cities < 1 || o.cities > 20) bad(fmt::format("--cities {}: expected 1 to 20", o.cities));
  if (o.locations_min < 2 || o.locations_max < o.locations_min || o.locations_max > 30)
    bad(fmt::format("--locations {},{}: expected 2 <= min <= max <= 30", o.locations_min,
                    o.locations_max));
  if (o.packages_min < 1 || o.packages_max < o.packages_min || o.packages_max > 30)
    bad(fmt::format("--packages {},{}: expected 1 <= min <= max <= 30", o.packages_min,
                    o.packages_max));
  if (o.goals_min < 1 || o.goals_max < o.goals_min)
    bad(fmt::format("--goals {},{}: expected 1 <= min <= max", o.goals_min, o.goals_max));
  if (o.locked_probability < 0 || o.locked_probability > 1)
    bad(fmt::format("--locked {}: expected a probability from 0 to 1", o.locked_probability));
}

struct Package {
  std::string name;
  int city = 0, location = 0;  // location index within its city
  int below = -1;              // index into the package list, -1: on the ground
  bool clear = true;
  bool key = false;
};

}  // namespace

std::string generate_difficultlogistics(const LogisticsOptions& options, uint64_t seed,
                                        const std::string& name) {
  check_options(options);
  Random random(seed);
  const bool reference = options.profile == Profile::kReference;
  const int cities = options.cities;
  std::vector<int> locations(cities);
  std::vector<int> airport(cities);
  std::vector<std::vector<std::pair<int, int>>> roads(cities);
  std::vector<int> locked(cities, -1), panel(cities, -1);
  std::vector<Package> packages;
  std::vector<int> truck_at(cities);
  for (int c = 0; c < cities; ++c) {
    const int n = random.between(options.locations_min, options.locations_max);
    locations[c] = n;
    airport[c] = random.below(n);
    // A spanning tree (each location joins an earlier one) and about n/3 extra roads.
    for (int k = 1; k < n; ++k) roads[c].push_back({random.below(k), k});
    for (int extra = random.below(n / 3 + 1); extra > 0; --extra) {
      const int a = random.below(n), b = random.below(n);
      if (a == b) continue;
      const std::pair<int, int> edge(std::min(a, b), std::max(a, b));
      if (std::find(roads[c].begin(), roads[c].end(), edge) == roads[c].end()) {
        roads[c].push_back(edge);
      }
    }
    truck_at[c] = random.below(n);
    const int count = random.between(options.packages_min, options.packages_max);
    std::vector<int> top(n, -1);  // the top package of each location's stack
    std::vector<int> height(n, 0);
    for (int k = 0; k < count; ++k) {
      Package p;
      p.name = fmt::format("pkg{}_{}", c + 1, k + 1);
      p.city = c;
      p.location = random.below(n);
      if (reference) {
        // Stacks of at most two: the next location round that has room (the lowest if none).
        int lowest = p.location;
        for (int step = 0; step < n && height[p.location] >= 2; ++step) {
          p.location = (p.location + 1) % n;
          if (height[p.location] < height[lowest]) lowest = p.location;
        }
        if (height[p.location] >= 2) p.location = lowest;
      }
      ++height[p.location];
      const int index = static_cast<int>(packages.size());
      if (top[p.location] >= 0) {
        p.below = top[p.location];
        packages[p.below].clear = false;
      }
      top[p.location] = index;
      packages.push_back(p);
    }
    // A locked hub: not the airport, not where the truck starts; its panel elsewhere.
    if (n >= 3 && random.chance(options.locked_probability)) {
      const int hub = random.below(n);
      const int from = random.below(n);
      if (hub != airport[c] && hub != truck_at[c] && from != hub) {
        locked[c] = hub;
        panel[c] = from;
      }
    }
  }
  // One key per locked city (kReference: per city), in that city (a key may also be a goal
  // package).
  for (int c = 0; c < cities; ++c) {
    if (locked[c] < 0 && !reference) continue;
    std::vector<int> candidates;
    for (int i = 0; i < static_cast<int>(packages.size()); ++i) {
      if (packages[i].city == c && packages[i].location != locked[c]) candidates.push_back(i);
    }
    if (candidates.empty()) {
      locked[c] = panel[c] = -1;
      continue;
    }
    if (reference) {
      // Not a key already (a city without candidates of its own keeps no key).
      candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                      [&](int i) { return packages[i].key; }),
                       candidates.end());
      if (candidates.empty()) continue;
    }
    packages[candidates[random.below(static_cast<int>(candidates.size()))]].key = true;
  }
  auto loc = [](int c, int k) { return fmt::format("l{}_{}", c + 1, k + 1); };

  std::string out =
      fmt::format("(define (problem {})\n  (:domain difficultlogistics)\n  (:objects\n  ", name);
  for (const Package& p : packages) out += p.name + " ";
  out += "; packages\n  ";
  for (int c = 0; c < cities; ++c) out += fmt::format("truck{}_1 ", c + 1);
  out += "; trucks\n  ";
  for (int c = 0; c < cities; ++c) out += fmt::format("plane{} ", c + 1);
  out += "; airplanes\n  ";
  for (int c = 0; c < cities; ++c)
    for (int k = 0; k < locations[c]; ++k) out += loc(c, k) + " ";
  out += "; locations\n  ";
  for (int c = 0; c < cities; ++c) out += fmt::format("city{} ", c + 1);
  out += "; cities\n  )\n  (:init\n";
  for (const Package& p : packages) out += fmt::format("  (OBJ {})\n", p.name);
  for (int c = 0; c < cities; ++c) out += fmt::format("  (TRUCK truck{}_1)\n", c + 1);
  for (int c = 0; c < cities; ++c) out += fmt::format("  (AIRPLANE plane{})\n", c + 1);
  for (int c = 0; c < cities; ++c)
    for (int k = 0; k < locations[c]; ++k) out += fmt::format("  (LOCATION {})\n", loc(c, k));
  for (int c = 0; c < cities; ++c) out += fmt::format("  (CITY city{})\n", c + 1);
  for (int c = 0; c < cities; ++c) out += fmt::format("  (AIRPORT {})\n", loc(c, airport[c]));
  for (const Package& p : packages)
    if (p.key) out += fmt::format("  (key-package {})\n", p.name);
  for (int c = 0; c < cities; ++c) {
    for (int k = 0; k < locations[c]; ++k) {
      const bool ground_taken = std::any_of(
          packages.begin(), packages.end(),
          [&](const Package& p) { return p.city == c && p.location == k && p.below < 0; });
      if (!ground_taken) out += fmt::format("  (ground-free {})\n", loc(c, k));
    }
  }
  for (int c = 0; c < cities; ++c) {
    if (locked[c] < 0) continue;
    out += fmt::format("  (locked {})\n  (switch-for {} {})\n", loc(c, locked[c]), loc(c, panel[c]),
                       loc(c, locked[c]));
  }
  for (int c = 0; c < cities; ++c)
    for (int k = 0; k < locations[c]; ++k)
      out += fmt::format("  (in-city {} city{})\n", loc(c, k), c + 1);
  for (int c = 0; c < cities; ++c) {
    for (const auto& [a, b] : roads[c]) {
      out += fmt::format("  (road {} {})\n  (road {} {})\n", loc(c, a), loc(c, b), loc(c, b),
                         loc(c, a));
    }
  }
  for (int a = 0; a < cities; ++a)
    for (int b = 0; b < cities; ++b)
      if (a != b)
        out += fmt::format("  (air-link {} {})\n", loc(a, airport[a]), loc(b, airport[b]));
  for (int c = 0; c < cities; ++c)
    out += fmt::format("  (at truck{}_1 {})\n", c + 1, loc(c, truck_at[c]));
  // Planes start at random airports.
  for (int c = 0; c < cities; ++c) {
    const int at = random.below(cities);
    out += fmt::format("  (at plane{} {})\n", c + 1, loc(at, airport[at]));
  }
  for (const Package& p : packages)
    out += fmt::format("  (at {} {})\n", p.name, loc(p.city, p.location));
  for (const Package& p : packages) {
    if (p.below < 0) {
      out += fmt::format("  (on-ground {})\n", p.name);
    } else {
      out += fmt::format("  (on {} {})\n", p.name, packages[p.below].name);
    }
  }
  for (const Package& p : packages)
    if (p.clear) out += fmt::format("  (clear {})\n", p.name);
  for (int c = 0; c < cities; ++c) out += fmt::format("  (slot-free truck{}_1)\n", c + 1);
  for (int c = 0; c < cities; ++c) out += fmt::format("  (slot-free plane{})\n", c + 1);
  out += "  )\n  (:goal\n    (and\n";
  // Goals: distinct packages, each to a location other than its own, preferring another city.
  const int goals = std::min<int>(random.between(options.goals_min, options.goals_max),
                                  static_cast<int>(packages.size()));
  std::vector<int> order(packages.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  for (size_t i = order.size(); i > 1; --i)
    std::swap(order[i - 1], order[random.below(static_cast<int>(i))]);
  if (reference) {
    // Buried packages (one on top) first, as the reference goals mostly are.
    std::stable_partition(order.begin(), order.end(),
                          [&](int i) { return !packages[i].clear; });
  }
  for (int g = 0; g < goals; ++g) {
    const Package& p = packages[order[g]];
    int city = cities > 1 ? random.below(cities) : 0;
    if (reference) {
      city = p.city;
      if (cities > 1 && random.below(3) == 0) city = (p.city + 1 + random.below(cities - 1)) % cities;
    }
    int at = random.below(locations[city]);
    if (city == p.city && at == p.location) at = (at + 1) % locations[city];
    if (reference) {
      // Neither its own place nor a locked hub (the relaxation keeps a goal's hub locked).
      for (int step = 0; step < locations[city] &&
                         ((city == p.city && at == p.location) || at == locked[city]);
           ++step) {
        at = (at + 1) % locations[city];
      }
    }
    out += fmt::format("      (at {} {})\n", p.name, loc(city, at));
  }
  out += "    )\n  )\n)\n";
  return out;
}

}  // namespace flax::domains
