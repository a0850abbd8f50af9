#include "arrays.h"
namespace hoikit::python {
void BindHand(py::module_& m) { (void)m; }
}  // namespace hoikit::python
