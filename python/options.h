// Options structs as keyword arguments. Each Options struct is bound as a Python class
// whose attributes are its fields (def_readwrite), so its defaults are the C++ ones;
// a function taking **kwargs starts from a default-constructed struct and sets one
// attribute per keyword:
//
//   hoikit.triangulate_robust(rig, pixels, inlier_radius_px=20, refinement_max_iterations=5)
//
// A nested struct's fields are reached with its field name as a prefix
// ("refinement_", "adaptive_"). An enum field also takes its member's name as a string
// (method="subset"). An unknown keyword is a TypeError naming it; the struct's Check()
// then refuses a value out of range with hoikit.UsageError naming the field.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

namespace hoikit::python {

namespace py = pybind11;

// Sets the attributes of `target` (a bound Options object) from `kwargs`. `nested`
// lists (prefix, attribute) pairs: a keyword "prefix" + name sets target.attribute.name.
// Returns the keywords it did not use when `allow_unused`, otherwise raises TypeError.
void ApplyKwargs(py::object target, const py::kwargs& kwargs,
                 const std::vector<std::pair<std::string, std::string>>& nested = {});

// A default-constructed T (bound), updated from kwargs, checked (T::Check()).
template <typename T>
T OptionsFromKwargs(const py::kwargs& kwargs,
                    const std::vector<std::pair<std::string, std::string>>& nested = {}) {
  py::object object = py::cast(T{});
  ApplyKwargs(object, kwargs, nested);
  T options = object.cast<T>();
  options.Check();
  return options;
}

// "Name(a=1, b=2.5, ...)" from the attributes listed, for __repr__ of summaries.
std::string ReprOf(py::handle object, const char* type_name,
                   const std::vector<const char*>& attributes);

}  // namespace hoikit::python
