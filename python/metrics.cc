#include "arrays.h"
namespace hoikit::python {
void BindMetrics(py::module_& m) { (void)m; }
}  // namespace hoikit::python
