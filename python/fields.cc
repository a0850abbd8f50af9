// The interaction fields of seed 003 §A (metrics/interaction_fields.h), as
// `hoikit eval fields` computes them for one frame.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "arrays.h"
#include "hoikit/metrics/interaction_fields.h"

namespace hoikit::python {

void BindFields(py::module_& m) {
  m.def("interaction_fields", [](py::handle right, py::handle left, py::handle tool,
                                 py::handle object, double clamp) {
          if (!(clamp > 0.0)) throw py::value_error("clamp: must be > 0 metres (inf: none)");
          std::map<char, Eigen::Matrix3Xd> meshes;
          const std::pair<char, py::handle> given[] = {
              {'r', right}, {'l', left}, {'t', tool}, {'o', object}};
          const char* names[] = {"right", "left", "tool", "object"};
          for (int i = 0; i < 4; ++i) {
            if (given[i].second.is_none()) continue;
            Array v = AsArray(given[i].second, names[i], {-1, 3}, "(N, 3)");
            RequireFinite(v, names[i]);
            meshes[given[i].first] = ToColumns(v);
          }
          std::map<std::string, Eigen::VectorXd> fields;
          {
            py::gil_scoped_release release;
            fields = ComputeInteractionFields(meshes, clamp);
          }
          py::dict out;
          for (const auto& [name, field] : fields) {
            Array a = NewArray({static_cast<py::ssize_t>(field.size())});
            std::copy(field.data(), field.data() + field.size(), a.mutable_data());
            out[py::str(name)] = a;
          }
          return out;
        }, py::arg("right") = py::none(), py::arg("left") = py::none(),
        py::arg("tool") = py::none(), py::arg("object") = py::none(),
        py::arg("clamp") = std::numeric_limits<double>::infinity(), R"doc(
Seed 003 §A's interaction fields of one frame: with the right hand r, left hand l,
tool t and target object o (posed vertices (N, 3) in one common frame, metres), the
fields "rt", "tr", "lo", "ol", "to", "ot", where field "ab" holds for every vertex of
mesh a the distance to the nearest vertex of mesh b (metres), clamped at `clamp`
(ARCTIC: 0.1 m; default none). A field is computed when both of its meshes are given;
an empty mesh gives +inf distances to it. Returns {name: (N_a,) array}.)doc");
}

}  // namespace hoikit::python
