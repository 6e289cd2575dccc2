// The `flax._flax` extension: exception types, translation of flax::FlaxError, and the bindings
// of python/src/planning.cpp and python/src/mazenamo.cpp.
#include <Python.h>

#include <string>

#include "bindings.hpp"
#include "flax/errors.hpp"

namespace flax::python {
namespace {

// The exception types live as long as the interpreter: the module holds one reference and these
// handles another that is never dropped, since a translator may run during interpreter shutdown.
struct ErrorTypes {
  py::handle base, usage, invalid_plan, bad_input, parse, unsupported, internal;
};
ErrorTypes error_types;

py::handle new_error_type(py::module_& m, const char* name, py::handle bases, const char* doc) {
  const std::string qualified = std::string("flax.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(type));
  return py::handle(type);
}

// Decodes with replacement: messages quote user files, which need not be UTF-8.
py::str message_text(const char* what) {
  const std::string text(what);
  PyObject* str =
      PyUnicode_DecodeUTF8(text.data(), static_cast<Py_ssize_t>(text.size()), "replace");
  if (str == nullptr) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(str);
}

void raise_flax_error(py::handle type, const FlaxError& error, const SourceLocation* where) {
  py::str message = message_text(error.what());
  py::object instance = type(message);
  instance.attr("exit_code") = static_cast<int>(error.code());
  instance.attr("message") = message;
  if (where != nullptr) {
    instance.attr("file") = message_text(where->file.c_str());
    instance.attr("line") = where->line > 0 ? py::object(py::int_(where->line)) : py::none();
    instance.attr("column") = where->column > 0 ? py::object(py::int_(where->column)) : py::none();
  }
  PyErr_SetObject(type.ptr(), instance.ptr());
}

py::handle type_for(ExitCode code) {
  switch (code) {
    case ExitCode::kUsage:
      return error_types.usage;
    case ExitCode::kInvalidPlan:
      return error_types.invalid_plan;
    case ExitCode::kBadInput:
      return error_types.bad_input;
    case ExitCode::kUnsupported:
      return error_types.unsupported;
    case ExitCode::kInternal:
      return error_types.internal;
    default:
      return error_types.base;
  }
}

void translate(std::exception_ptr pending) {
  try {
    if (pending) std::rethrow_exception(pending);
  } catch (const ParseError& error) {
    raise_flax_error(error_types.parse, error, &error.where());
  } catch (const FlaxError& error) {
    raise_flax_error(type_for(error.code()), error, nullptr);
  }
}

}  // namespace
}  // namespace flax::python

PYBIND11_MODULE(_flax, m) {
  using namespace flax::python;
  m.doc() = "The C++ half of the flax package; import flax instead.";
  ErrorTypes& t = error_types;
  t.base = new_error_type(m, "FlaxError", PyExc_Exception,
                          "A failure of Flax. .exit_code is the code the flax command exits "
                          "with for it (docs/exit-codes.md), .message the one-line message.");
  t.usage = new_error_type(m, "UsageError", py::make_tuple(t.base, py::handle(PyExc_ValueError)),
                           "A bad argument: unknown method or engine, a limit out of range, a "
                           "method that needs a model the domain does not ship (exit code 2).");
  t.invalid_plan = new_error_type(m, "InvalidPlanError", t.base,
                                  "A plan that does not apply to its task where one must, e.g. "
                                  "when drawing it (exit code 1).");
  t.bad_input = new_error_type(m, "BadInputError", t.base,
                               "Input that cannot be read or is malformed: a missing file, bad "
                               "PDDL, plan, map, rule or model file (exit code 33).");
  t.parse = new_error_type(m, "ParseError", t.bad_input,
                           "Malformed text at a known place: .file, .line and .column (1-based) "
                           "say where; the message starts with file:line:column (exit code 33).");
  t.unsupported = new_error_type(m, "UnsupportedError", t.base,
                                 "Well-formed PDDL that uses a feature Flax refuses, e.g. "
                                 "conditional effects (exit code 34).");
  t.internal = new_error_type(m, "InternalError", t.base,
                              "A bug in Flax: one of its invariants failed (exit code 35).");
  py::register_exception_translator(&translate);

  m.attr("__version__") = FLAX_VERSION;
  bind_planning(m);
  bind_mazenamo(m);
  bind_scene(m);
}
