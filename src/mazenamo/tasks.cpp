// Tasks from maps and from files that hold either PDDL or a map.
#include <cctype>
#include <mutex>

#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"
#include "flax/pddl.hpp"
#include "mazenamo/internal.hpp"

namespace flax::mazenamo {

std::shared_ptr<const Domain> builtin_domain() {
  static const std::shared_ptr<const Domain> domain =
      parse_domain(domain_pddl(), "<built-in mazenamo domain>");
  return domain;
}

LiftedTask task_from_map(const Map& map, std::shared_ptr<const Domain> domain,
                         const std::string& problem_name) {
  if (!domain) domain = builtin_domain();
  return parse_problem(write_problem(map, problem_name), "<" + problem_name + ">",
                       std::move(domain));
}

LiftedTask load_task_or_map(const std::string& path, const std::string& domain_path) {
  std::string text = read_text_file(path);
  // Skip blanks and ';' comments to find the first meaningful character.
  size_t pos = 0;
  while (pos < text.size()) {
    if (text[pos] == ';') {
      size_t end = text.find('\n', pos);
      pos = end == std::string::npos ? text.size() : end + 1;
    } else if (std::isspace(static_cast<unsigned char>(text[pos]))) {
      ++pos;
    } else {
      break;
    }
  }
  std::shared_ptr<const Domain> domain =
      domain_path.empty() ? builtin_domain() : load_domain(domain_path);
  if (pos < text.size() && text[pos] == '(') return parse_problem(text, path, domain);
  Map map = (pos < text.size() && text[pos] == '{') ? parse_map_json(text, path)
                                                      : parse_map_text(text, path);
  return task_from_map(map, domain);
}

}  // namespace flax::mazenamo
