// hoikit::Error -> hoikit.errors (python/hoikit/errors.py), by exit-code category.
#include <pybind11/pybind11.h>

#include "hoikit/core/check.h"
#include "hoikit/core/error.h"

namespace hoikit::python {

namespace py = pybind11;

namespace {

const char* ClassName(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::kUsage:
      return "UsageError";
    case ErrorKind::kBadInput:
      return "BadInputError";
    case ErrorKind::kIo:
      return "IoError";
    case ErrorKind::kInternal:
      break;
  }
  return "InternalError";
}

void Raise(const Error& error) {
  py::object errors = py::module_::import("hoikit.errors");
  py::object type = errors.attr(ClassName(error.kind()));
  std::string field = error.where().field;
  // An option check names the field; in Python that is the keyword argument.
  if (const auto* option = dynamic_cast<const OptionError*>(&error)) {
    field = option->field();
  }
  py::object instance = type(error.what(), py::arg("message") = error.message(),
                             py::arg("file") = error.where().file,
                             py::arg("line") = error.where().line,
                             py::arg("field") = field, py::arg("hint") = error.hint());
  PyErr_SetObject(type.ptr(), instance.ptr());
}

}  // namespace

void BindErrors(py::module_& m) {
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& error) {
      Raise(error);
    }
  });
  m.def("_raise_test_error", [](int kind, const std::string& file, int line,
                                const std::string& field) {
    throw Error(static_cast<ErrorKind>(kind), "test error", ErrorLocation(file, line, field),
                "a hint");
  }, "Raises a hoikit::Error of the given kind (for the tests of the translation).");
}

}  // namespace hoikit::python
