// Shared pieces of the `flax._flax` extension module (python/src/*.cpp).
//
// Contract:
// - The extension is the thin C++ half of the `flax` Python package (python/flax/): it calls the
//   library of include/flax/ exactly as the `flax` command does (src/cli/) and returns plain
//   Python values (dicts, lists, str); the package turns them into documented result objects.
// - Every long call (parsing, planning, validating, scoring, generating, drawing) releases the GIL
//   once its arguments are converted, so other Python threads run meanwhile. Task objects are
//   immutable after construction, so several threads may plan on one Task at once.
// - A flax::FlaxError escaping a binding becomes flax.FlaxError (or the subclass of its family)
//   with .exit_code, .message and, for input errors, .file/.line/.column (python/flax/__init__.py
//   documents the hierarchy).
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "flax/lifted_task.hpp"

namespace flax::python {

namespace py = pybind11;

// A parsed task shared with Python. The LiftedTask is never modified after parsing.
struct TaskHandle {
  std::shared_ptr<const LiftedTask> task;
  std::string domain_label;   // the domain's file, or "<domain>" for PDDL text
  std::string problem_label;  // likewise "<problem>"
};

// Defines flax._flax.Task and the module functions parse/plan/validate/score.
void bind_planning(py::module_& m);

// Defines the submodule flax._flax.mazenamo.
void bind_mazenamo(py::module_& m);

// Defines the submodule flax._flax.scene.
void bind_scene(py::module_& m);

}  // namespace flax::python
