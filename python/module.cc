// The `hoikit._hoikit` extension module: one Bind* function per bound area, each in its
// own file (docs/python.md lists what is bound).
#include <pybind11/pybind11.h>

namespace hoikit::python {
namespace py = pybind11;
void BindErrors(py::module_& m);
void BindCore(py::module_& m);
void BindGeometry(py::module_& m);
void BindCamera(py::module_& m);
void BindCalibrationIo(py::module_& m);
void BindTriangulation(py::module_& m);
void BindSmoothing(py::module_& m);
void BindMarkers(py::module_& m);
void BindSync(py::module_& m);
void BindHand(py::module_& m);
void BindBodyPose(py::module_& m);
void BindRanging(py::module_& m);
void BindRangingPaper(py::module_& m);
void BindMetrics(py::module_& m);
void BindObjectMetrics(py::module_& m);
void BindFields(py::module_& m);
void BindSimHands(py::module_& m);
void BindSimBox(py::module_& m);
void BindSimHandsMono(py::module_& m);
void BindSimSurfaceMarkers(py::module_& m);
void BindSimBoardRig(py::module_& m);
void BindSimHandover(py::module_& m);
void BindBoards(py::module_& m);
void BindIntrinsics(py::module_& m);
void BindHandFit(py::module_& m);
}  // namespace hoikit::python

PYBIND11_MODULE(_hoikit, m) {
  namespace hp = hoikit::python;
  m.doc() = "hoikit: measuring hands and objects with cameras (C++ bindings).";
  hp::BindErrors(m);
  hp::BindCore(m);
  hp::BindGeometry(m);
  hp::BindCamera(m);
  hp::BindCalibrationIo(m);
  hp::BindTriangulation(m);
  hp::BindSmoothing(m);
  hp::BindMarkers(m);
  hp::BindSync(m);
  hp::BindHand(m);
  hp::BindBodyPose(m);
  hp::BindRanging(m);
  hp::BindRangingPaper(m);
  hp::BindMetrics(m);
  hp::BindObjectMetrics(m);
  hp::BindFields(m);
  hp::BindSimHands(m);
  hp::BindSimBox(m);
  hp::BindSimHandsMono(m);
  hp::BindSimSurfaceMarkers(m);
  hp::BindSimBoardRig(m);
  hp::BindSimHandover(m);
  hp::BindBoards(m);
  hp::BindIntrinsics(m);
  hp::BindHandFit(m);
}
