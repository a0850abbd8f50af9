// core/parallel.h: the number of threads hoikit's parallel loops use.
#include <pybind11/pybind11.h>

#include "hoikit/core/parallel.h"

namespace hoikit::python {

namespace py = pybind11;

void BindCore(py::module_& m) {
  m.def("set_num_threads", &SetNumThreads, py::arg("num_threads"),
        "Threads of hoikit's parallel loops (the batch triangulation); 0 = all cores.");
}

}  // namespace hoikit::python
