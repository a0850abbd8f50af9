#include "arrays.h"
namespace hoikit::python {
void BindMarkers(py::module_& m) { (void)m; }
}  // namespace hoikit::python
