// flax._flax.mazenamo: the generator, the map formats and the renderer of include/flax/
// mazenamo.hpp, as `flax mazenamo` and `flax render` use them (src/cli/mazenamo_command.cpp, render.cpp).
#include "flax/mazenamo.hpp"

#include <fmt/format.h>
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "flax/errors.hpp"
#include "flax/pddl.hpp"
#include "flax/plan.hpp"

namespace flax::python {
namespace {

namespace mz = flax::mazenamo;

// Object name -> ObjectSet value, for drawing a method's object sets.
using NamedSets = std::optional<std::vector<std::pair<std::string, int>>>;

// The first character that is neither blank nor inside a ';' comment, or '\0'.
char first_meaningful(const std::string& text) {
  size_t pos = 0;
  while (pos < text.size()) {
    if (text[pos] == ';') {
      const size_t end = text.find('\n', pos);
      pos = end == std::string::npos ? text.size() : end + 1;
    } else if (std::isspace(static_cast<unsigned char>(text[pos]))) {
      ++pos;
    } else {
      return text[pos];
    }
  }
  return '\0';
}

mz::Map parse_map(const std::string& text, const std::string& label) {
  return first_meaningful(text) == '{' ? mz::parse_map_json(text, label)
                                       : mz::parse_map_text(text, label);
}

std::string heading_of(const mz::Map& map) { return mz::to_string(map.heading); }

// A task from a PDDL problem (against `domain`, or the built-in MazeNamo domain) or a map, text
// or file: as mazenamo::load_task_or_map(), also for text.
TaskHandle load_task(const std::optional<std::string>& text, const std::string& label,
                     const std::optional<std::string>& domain_text,
                     const std::string& domain_label) {
  TaskHandle handle;
  handle.problem_label = label;
  handle.domain_label = domain_label.empty() ? "<mazenamo>" : domain_label;
  py::gil_scoped_release release;
  const std::string contents = text ? *text : read_file(label);
  std::shared_ptr<const Domain> domain;
  if (domain_text) {
    domain = parse_domain(*domain_text, domain_label);
  } else if (!domain_label.empty()) {
    domain = load_domain(domain_label);
  } else {
    domain = mz::builtin_domain();
  }
  if (first_meaningful(contents) == '(') {
    handle.task = std::make_shared<const LiftedTask>(parse_problem(contents, label, domain));
  } else {
    handle.task =
        std::make_shared<const LiftedTask>(mz::task_from_map(parse_map(contents, label), domain));
  }
  return handle;
}

std::vector<mz::Map> states_of(const LiftedTask& task, const std::optional<std::string>& plan_text,
                               const std::optional<std::string>& plan_label,
                               std::vector<std::string>* actions) {
  if (!plan_label) return {mz::map_from_task(task)};
  const Plan plan =
      plan_text ? parse_plan(*plan_text, *plan_label, task) : load_plan(*plan_label, task);
  if (actions != nullptr) {
    for (const PlanStep& step : plan.steps) actions->push_back(step_string(step, task));
  }
  return mz::plan_states(task, plan);
}

mz::RenderOptions render_options(const LiftedTask& task, int cell, const NamedSets& sets) {
  mz::RenderOptions options;
  options.cell_pixels = cell;
  if (sets) {
    std::vector<std::pair<std::string, mz::ObjectSet>> named;
    for (const auto& [name, set] : *sets) {
      if (set < 0 || set > static_cast<int>(mz::ObjectSet::kRule)) {
        throw FlaxError(ExitCode::kUsage,
                        fmt::format("object set {} of '{}' is not 0..3", set, name));
      }
      named.emplace_back(name, static_cast<mz::ObjectSet>(set));
    }
    options.marks = mz::object_marks(task, named);
  }
  return options;
}

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// Draws the final state to `out` (.png, .svg, or .html for the plan player) and, with `frames`,
// one image per state; returns the frame paths.
std::vector<std::string> render(const TaskHandle& handle,
                                const std::optional<std::string>& plan_text,
                                const std::optional<std::string>& plan_label,
                                const std::string& out, const std::string& frames,
                                const std::string& frame_format, int cell, const NamedSets& sets,
                                const std::string& title) {
  py::gil_scoped_release release;
  const LiftedTask& task = *handle.task;
  std::vector<std::string> actions;
  const std::vector<mz::Map> states = states_of(task, plan_text, plan_label, &actions);
  const mz::RenderOptions options = render_options(task, cell, sets);
  if (!out.empty()) {
    const std::string ext = lower_extension(out);
    if (ext == ".html" || ext == ".htm") {
      const std::string page = mz::render_html(states, actions, title, options);
      std::ofstream file(out, std::ios::binary | std::ios::trunc);
      file << page;
      if (!file.flush()) throw FlaxError(ExitCode::kBadInput, out + ": cannot write file");
    } else {
      mz::render_image(states.back(), out, options);
    }
  }
  if (frames.empty()) return {};
  return mz::render_frames(states, frames, frame_format, options);
}

py::bytes render_png(const TaskHandle& handle, const std::optional<std::string>& plan_text,
                     const std::optional<std::string>& plan_label, int cell,
                     const NamedSets& sets) {
  std::string png;
  {
    py::gil_scoped_release release;
    const std::vector<mz::Map> states = states_of(*handle.task, plan_text, plan_label, nullptr);
    png = mz::render_png(states.back(), render_options(*handle.task, cell, sets));
  }
  return py::bytes(png);
}

mz::Map generate(int size, uint64_t seed, int wall_ppm, int heavy_ppm, int light_ppm) {
  mz::GeneratorOptions options;
  options.size = size;
  options.wall_ppm = wall_ppm;
  options.heavy_ppm = heavy_ppm;
  options.light_ppm = light_ppm;
  py::gil_scoped_release release;
  return mz::generate(options, seed);
}

py::tuple cell_of(const mz::Map& map, int cell) {
  return py::make_tuple(map.row(cell), map.col(cell));
}

}  // namespace

void bind_mazenamo(py::module_& parent) {
  py::module_ m = parent.def_submodule("mazenamo", "MazeNamo maps, generator and renderer");
  py::class_<mz::Map>(m, "Maze",
                      "A MazeNamo map: an n x n grid (row 0 at the top), the robot's cell and "
                      "heading, the goal cell, and whether the robot holds a light box.")
      .def_property_readonly("size", [](const mz::Map& map) { return map.size; })
      .def_property_readonly(
          "robot", [](const mz::Map& map) { return cell_of(map, map.robot); },
          "(row, col) of the robot")
      .def_property_readonly("heading", &heading_of, "'up', 'right', 'down' or 'left'")
      .def_property_readonly(
          "goal", [](const mz::Map& map) { return cell_of(map, map.goal); },
          "(row, col) of the goal")
      .def_property_readonly("holding_light", [](const mz::Map& map) { return map.holding_light; })
      .def_property_readonly("text", &mz::map_to_text, "the text map format (docs/mazenamo.md)")
      .def_property_readonly("json", &mz::map_to_json, "the JSON map format (docs/mazenamo.md)")
      .def("pddl", &mz::write_problem, py::arg("name") = "mazenamo_problem",
           "the PDDL problem in the reference encoding, for the MazeNamo domain")
      .def(
          "task",
          [](const mz::Map& map, const std::string& name) {
            TaskHandle handle;
            handle.domain_label = "<mazenamo>";
            handle.problem_label = "<" + name + ">";
            handle.task = std::make_shared<const LiftedTask>(mz::task_from_map(map, nullptr, name));
            return handle;
          },
          py::arg("name") = "mazenamo_problem", "the map as a flax.Task of the built-in domain")
      .def(py::self == py::self)
      .def("__repr__",
           [](const mz::Map& map) {
             return fmt::format(
                 "<flax.mazenamo.Maze {0}x{0}, robot at ({1}, {2}) facing {3}, "
                 "goal at ({4}, {5})>",
                 map.size, map.row(map.robot), map.col(map.robot), heading_of(map),
                 map.row(map.goal), map.col(map.goal));
           })
      .def("__str__", &mz::map_to_text)
      .def(
          py::pickle([](const mz::Map& map) { return mz::map_to_json(map); },
                     [](const std::string& json) { return mz::parse_map_json(json, "<pickle>"); }));

  m.def("generate", &generate, py::arg("size"), py::arg("seed"), py::arg("wall_ppm"),
        py::arg("heavy_ppm"), py::arg("light_ppm"));
  m.def("maze_seed", &mz::maze_seed, py::arg("dataset_seed"), py::arg("index"));
  m.def("domain_pddl", &mz::domain_pddl);
  m.def(
      "parse_map",
      [](const std::string& text, const std::string& label) {
        py::gil_scoped_release release;
        return parse_map(text, label);
      },
      py::arg("text"), py::arg("label"));
  m.def(
      "map_from_task",
      [](const TaskHandle& handle) {
        py::gil_scoped_release release;
        return mz::map_from_task(*handle.task);
      },
      py::arg("task"));
  m.def("load_task", &load_task, py::arg("text"), py::arg("label"), py::arg("domain_text"),
        py::arg("domain_label"));
  m.def("render", &render, py::arg("task"), py::arg("plan_text"), py::arg("plan_label"),
        py::arg("out"), py::arg("frames"), py::arg("frame_format"), py::arg("cell"),
        py::arg("sets"), py::arg("title"));
  m.def("render_png", &render_png, py::arg("task"), py::arg("plan_text"), py::arg("plan_label"),
        py::arg("cell"), py::arg("sets"));
}

}  // namespace flax::python
