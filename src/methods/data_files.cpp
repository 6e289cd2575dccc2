// Locating the shipped data (domains, rules, models) at run time.


#include <cctype>
#include <cstdlib>
#include <filesystem>

#include "flax/methods.hpp"

namespace flax {

namespace {

std::vector<std::filesystem::path> data_roots() {
  std::vector<std::filesystem::path> roots;
  if (const char* env = std::getenv("FLAX_DATA_DIR"); env && *env) roots.emplace_back(env);
#ifdef FLAX_SOURCE_DIR
  roots.emplace_back(std::filesystem::path(FLAX_SOURCE_DIR) / "data");
#endif
  std::error_code error;
  auto exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) roots.push_back(exe.parent_path().parent_path() / "share" / "flax" / "data");
  return roots;
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::optional<std::string> find_data_file(const std::string& relative) {
  for (const auto& root : data_roots()) {
    std::error_code error;
    auto path = root / relative;
    if (std::filesystem::is_regular_file(path, error)) return path.string();
  }
  return std::nullopt;
}

std::optional<std::string> default_model_path(const std::string& domain_name, int seed) {
  return find_data_file(default_model_name(domain_name, seed));
}

std::string default_model_name(const std::string& domain_name, int seed) {
  if (seed == 0) return "models/" + lower(domain_name) + ".json";
  return "models/" + lower(domain_name) + "_seed" + std::to_string(seed) + ".json";
}

std::optional<std::string> default_relaxation_rules_path(const std::string& domain_name) {
  return find_data_file("rules/" + lower(domain_name) + "_relaxation_rules_1.json");
}

std::optional<std::string> default_complementary_rules_path(const std::string& domain_name) {
  return find_data_file("rules/" + lower(domain_name) + "_complementary_rules.json");
}

}  // namespace flax
