#include "arrays.h"
namespace hoikit::python {
void BindSync(py::module_& m) { (void)m; }
}  // namespace hoikit::python
