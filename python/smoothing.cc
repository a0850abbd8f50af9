#include "arrays.h"
namespace hoikit::python {
void BindSmoothing(py::module_& m) { (void)m; }
}  // namespace hoikit::python
