#include "options.h"

namespace hoikit::python {
namespace {

// Sets target.name = value; a string for an enum attribute is its member's name.
bool SetAttribute(py::object target, const std::string& name, py::handle value) {
  if (!py::hasattr(target, name.c_str())) return false;
  py::object current = target.attr(name.c_str());
  py::object converted = py::reinterpret_borrow<py::object>(value);
  if (py::isinstance<py::str>(value) && py::hasattr(current, "__members__")) {
    py::dict members = current.attr("__members__");
    if (!members.contains(value)) {
      std::string names;
      for (auto item : members) names += (names.empty() ? "" : ", ") + item.first.cast<std::string>();
      throw py::value_error(name + ": expected one of " + names + ", got '" +
                            value.cast<std::string>() + "'");
    }
    converted = members[value];
  }
  try {
    target.attr(name.c_str()) = converted;
  } catch (py::error_already_set&) {
    throw py::type_error(name + ": cannot take " +
                         py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                         " (expected " +
                         py::str(py::type::of(current).attr("__name__")).cast<std::string>() + ")");
  }
  return true;
}

}  // namespace

void ApplyKwargs(py::object target, const py::kwargs& kwargs,
                 const std::vector<std::pair<std::string, std::string>>& nested) {
  for (auto item : kwargs) {
    const std::string key = item.first.cast<std::string>();
    if (SetAttribute(target, key, item.second)) continue;
    bool set = false;
    for (const auto& [prefix, attribute] : nested) {
      if (key.rfind(prefix, 0) != 0) continue;
      py::object inner = target.attr(attribute.c_str());
      if (SetAttribute(inner, key.substr(prefix.size()), item.second)) {
        target.attr(attribute.c_str()) = inner;  // a copy for by-value members
        set = true;
        break;
      }
    }
    if (!set) throw py::type_error("unexpected keyword argument '" + key + "'");
  }
}

std::string ReprOf(py::handle object, const char* type_name,
                   const std::vector<const char*>& attributes) {
  std::string out = std::string(type_name) + "(";
  for (std::size_t i = 0; i < attributes.size(); ++i) {
    out += (i ? ", " : "") + std::string(attributes[i]) + "=" +
           py::repr(object.attr(attributes[i])).cast<std::string>();
  }
  return out + ")";
}

}  // namespace hoikit::python
