#include "arrays.h"
namespace hoikit::python {
void BindRanging(py::module_& m) { (void)m; }
}  // namespace hoikit::python
