// flax._flax.scene: the scene path of include/flax/scene.hpp (a robot's metric floor plan to a
// MazeNamo task, planned and exported as skills), as `flax scene` and `flax render` use it
// (src/cli/scene_command.cpp). Scenes come in as a file path or as JSON text; results go out as
// the same JSON documents the command writes (docs/scene.md), which python/flax/scene.py reads.
#include "flax/scene.hpp"

#include <pybind11/stl.h>

#include <cctype>
#include <cstdio>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "flax/errors.hpp"
#include "flax/mazenamo.hpp"

namespace flax::python {
namespace {

namespace sc = flax::scene;

// JSON text starts with '{' after blanks; anything else is a path.
bool is_json_text(const std::string& source) {
  for (char c : source) {
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    return c == '{';
  }
  return false;
}

sc::Scene read_scene(const std::string& source) {
  return is_json_text(source) ? sc::parse_scene(source, "<scene>") : sc::load_scene(source);
}

std::string label_of(const std::string& source) {
  return is_json_text(source) ? "<scene>" : source;
}

py::dict abstraction_dict(const sc::Scene& scene, const sc::Abstraction& a) {
  int stones = 0;
  for (const sc::Position& p : a.positions) stones += p.kind == sc::PositionKind::kSteppingStone;
  py::dict d;
  d["problem"] = a.problem_pddl;
  d["mapping"] = sc::mapping_json(scene, a);
  d["positions"] = a.positions.size();
  d["stepping_stones"] = stones;
  d["edges"] = a.edges.size();
  d["seed"] = a.seed;
  d["seconds"] = a.seconds;
  return d;
}

}  // namespace

void bind_scene(py::module_& parent) {
  py::module_ m = parent.def_submodule("scene", "robot scenes: abstraction, planning, skills");

  m.def(
      "load",
      [](const std::string& source) {
        sc::Scene scene;
        {
          py::gil_scoped_release release;
          scene = read_scene(source);
        }
        return sc::scene_to_json(scene);
      },
      py::arg("source"), "the scene (a path or JSON text), checked and written out as JSON");

  m.def(
      "abstract",
      [](const std::string& source, uint64_t seed) {
        sc::Scene scene;
        std::optional<sc::Abstraction> abstraction;
        {
          py::gil_scoped_release release;
          scene = read_scene(source);
          abstraction = sc::abstract_scene(scene, seed);
        }
        return abstraction_dict(scene, *abstraction);
      },
      py::arg("source"), py::arg("seed") = 0,
      "positions, stepping stones and adjacency of a scene: the PDDL problem and its mapping");

  m.def(
      "plan",
      [](const std::string& source, double time_limit, uint64_t seed, int max_packings,
         const std::string& method) {
        if (max_packings < 1) {
          throw FlaxError(ExitCode::kUsage, "max_packings " + std::to_string(max_packings) +
                                                ": expected at least 1");
        }
        sc::Scene scene;
        sc::ScenePlanResult result;
        std::string skills;
        {
          py::gil_scoped_release release;
          scene = read_scene(source);
          sc::ScenePlanOptions options;
          options.seed = seed;
          options.max_packings = max_packings;
          options.time_limit = time_limit;
          options.method = method;
          result = sc::plan_scene(scene, options);
          if (result.exit_code == ExitCode::kPlanFound) {
            skills = sc::skills_json(scene, label_of(source), result);
          }
        }
        // A planning outcome is a result; anything else (bad input, a bug) is the error it is.
        switch (result.exit_code) {
          case ExitCode::kPlanFound:
          case ExitCode::kUnsolvable:
          case ExitCode::kSearchExhausted:
          case ExitCode::kOutOfMemory:
          case ExitCode::kOutOfTime:
            break;
          default:
            throw FlaxError(result.exit_code, result.message);
        }
        py::dict d;
        d["exit_code"] = static_cast<int>(result.exit_code);
        d["message"] = result.message;
        d["method"] = result.method;
        d["skills"] = skills;
        d["plan"] = result.plan_text;
        d["seconds"] = result.seconds;
        py::list attempts;
        for (const sc::PackingAttempt& attempt : result.attempts) {
          py::dict a;
          a["seed"] = attempt.seed;
          a["positions"] = attempt.positions;
          a["edges"] = attempt.edges;
          a["status"] = attempt.status;
          a["detail"] = attempt.detail;
          a["seconds"] = attempt.seconds;
          attempts.append(a);
        }
        d["attempts"] = attempts;
        if (result.abstraction) d["abstraction"] = abstraction_dict(scene, *result.abstraction);
        return d;
      },
      py::arg("source"), py::arg("time_limit") = 0.0, py::arg("seed") = 0,
      py::arg("max_packings") = 3, py::arg("method") = "",
      "abstract, plan (flax with the shipped MazeNamo model by default), validate, export skills");

  m.def(
      "generate",
      [](int size, uint64_t seed, int boxes, double unit) {
        sc::SceneGeneratorOptions options;
        options.size = size;
        options.boxes = boxes;
        options.unit = unit;
        sc::Scene scene;
        {
          py::gil_scoped_release release;
          scene = sc::generate_scene(options, seed);
        }
        return sc::scene_to_json(scene);
      },
      py::arg("size") = 10, py::arg("seed") = 0, py::arg("boxes") = -1, py::arg("unit") = 1.0,
      "a warehouse-like scene (aisles of racks, light and heavy boxes, a robot and a goal)");

  m.def(
      "render",
      [](const std::string& source, const std::string& skills_file, const std::string& out,
         double pixels_per_unit, bool graph) {
        py::gil_scoped_release release;
        const sc::Scene scene = read_scene(source);
        sc::SceneRenderOptions options;
        options.pixels_per_unit = pixels_per_unit;
        options.graph = graph;
        const bool html = out.size() >= 5 && out.compare(out.size() - 5, 5, ".html") == 0;
        if (html) {
          const std::string page = sc::render_scene_html(scene, skills_file, label_of(source),
                                                          pixels_per_unit);
          std::FILE* file = std::fopen(out.c_str(), "wb");
          if (file == nullptr) throw FlaxError(ExitCode::kBadInput, out + ": cannot write file");
          const bool ok = std::fwrite(page.data(), 1, page.size(), file) == page.size();
          if (std::fclose(file) != 0 || !ok) {
            throw FlaxError(ExitCode::kBadInput, out + ": cannot write file");
          }
        } else {
          sc::render_scene(scene, skills_file, out, options);
        }
      },
      py::arg("source"), py::arg("skills") = "", py::arg("out"), py::arg("pixels_per_unit") = 48.0,
      py::arg("graph") = true, "a PNG or SVG of the scene (with a skill file: the robot's path), or "
      "the HTML skill player (.html)");
}

}  // namespace flax::python
