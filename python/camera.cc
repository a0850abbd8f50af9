// camera/: Camera (the models of camera_models.h) with projection, its inverse and
// Jacobians on (N, 3) / (N, 2) arrays, and the standard rigs' cameras.
#include <ceres/jet.h>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>

#include "arrays.h"
#include "hoikit/camera/camera.h"
#include "hoikit/camera/camera_models.h"

namespace hoikit::python {
namespace {

CameraModel ModelByName(const std::string& name) {
  CameraModel model;
  if (!ParseCameraModel(name, &model)) {
    throw py::value_error("model: expected 'opencv', 'opencv_rational' or 'fisheye', got '" +
                          name + "'");
  }
  return model;
}

// The rows of an (N, 3) array of points in the camera frame, refused when a point is
// not finite or not in front of the camera (z > 0), as Camera::ImgFromCam requires.
Array PointsInCam(py::handle points) {
  Array p = AsArray(points, "points_in_cam", {-1, 3}, "(N, 3)");
  RequireFinite(p, "points_in_cam");
  const double* d = p.data();
  for (py::ssize_t i = 0; i < p.shape(0); ++i) {
    if (!(d[3 * i + 2] > 0.0)) {
      throw py::value_error("points_in_cam[" + std::to_string(i) + "]: z = " +
                            std::to_string(d[3 * i + 2]) +
                            " m is not in front of the camera (z > 0)");
    }
  }
  return p;
}

// Pixel of one point with derivatives: d pixel / d point (2x3) and d pixel / d params
// (2xP), by forward-mode automatic differentiation through the model (ceres::Jet).
void ProjectWithJacobians(const Camera& camera, const double* x, double* pixel,
                          double* d_point, double* d_params) {
  constexpr int kMax = 12;
  const int num_params = static_cast<int>(camera.params.size());
  if (d_point != nullptr) {
    using Jet = ceres::Jet<double, 3>;
    Jet params[kMax];
    for (int i = 0; i < num_params; ++i) params[i] = Jet(camera.params[i]);
    const Jet xj[3] = {Jet(x[0], 0), Jet(x[1], 1), Jet(x[2], 2)};
    Jet out[2];
    ImgFromCamWithModel(camera.model, params, xj, out);
    for (int r = 0; r < 2; ++r) {
      pixel[r] = out[r].a;
      for (int c = 0; c < 3; ++c) d_point[3 * r + c] = out[r].v[c];
    }
  }
  if (d_params != nullptr) {
    using Jet = ceres::Jet<double, kMax>;
    Jet params[kMax];
    for (int i = 0; i < num_params; ++i) params[i] = Jet(camera.params[i], i);
    const Jet xj[3] = {Jet(x[0]), Jet(x[1]), Jet(x[2])};
    Jet out[2];
    ImgFromCamWithModel(camera.model, params, xj, out);
    for (int r = 0; r < 2; ++r) {
      pixel[r] = out[r].a;
      for (int c = 0; c < num_params; ++c) d_params[num_params * r + c] = out[r].v[c];
    }
  }
}

std::string CameraRepr(const Camera& c) {
  std::ostringstream out;
  out.precision(10);
  out << "Camera(model='" << CameraModelName(c.model) << "', width=" << c.width
      << ", height=" << c.height << ", params=[";
  for (std::size_t i = 0; i < c.params.size(); ++i) out << (i ? ", " : "") << c.params[i];
  out << "])";
  return out.str();
}

}  // namespace

void BindCamera(py::module_& m) {
  m.def("num_params", [](const std::string& model) { return NumParams(ModelByName(model)); },
        py::arg("model"),
        "Parameters of a model: 4 (fx, fy, cx, cy) + its distortion coefficients.");

  py::class_<Camera>(m, "Camera", R"doc(
One camera's intrinsics: model, image size (pixels) and parameters fx, fy, cx, cy
(pixels) followed by the model's distortion coefficients in OpenCV's order.
Models: 'opencv' (k1, k2, p1, p2, k3: cv2.projectPoints), 'opencv_rational'
(k1, k2, p1, p2, k3, k4, k5, k6), 'fisheye' (Kannala-Brandt k1..k4:
cv2.fisheye.projectPoints). Camera frame: x right, y down, z forward; pixel (0, 0)
is the centre of the top-left pixel.)doc")
      .def(py::init([](const std::string& model, int width, int height,
                       std::vector<double> params) {
             Camera c;
             c.model = ModelByName(model);
             c.width = width;
             c.height = height;
             c.params = std::move(params);
             c.Check();
             return c;
           }),
           py::arg("model"), py::arg("width"), py::arg("height"), py::arg("params"),
           "Checked: a wrong parameter count, image size or focal length, or a value "
           "that is not finite, raises BadInputError.")
      .def_static("pinhole", [](int width, int height, double fx, double fy, double cx,
                                double cy, const std::string& model) {
             Camera c = Camera::Pinhole(ModelByName(model), width, height, fx, fy, cx, cy);
             c.Check();
             return c;
           },
           py::arg("width"), py::arg("height"), py::arg("fx"), py::arg("fy"),
           py::arg("cx"), py::arg("cy"), py::arg("model") = "opencv",
           "A camera with zero distortion for `model`.")
      .def_property_readonly("model", [](const Camera& c) {
             return std::string(CameraModelName(c.model));
           })
      .def_readonly("width", &Camera::width, "pixels")
      .def_readonly("height", &Camera::height, "pixels")
      .def_property_readonly("params", [](const Camera& c) {
             return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
                 c.params.data(), static_cast<Eigen::Index>(c.params.size())));
           }, "fx, fy, cx, cy (pixels), then the distortion coefficients.")
      .def_property_readonly("K", &Camera::CameraMatrix, "The 3x3 camera matrix.")
      .def_property_readonly("distortion", [](const Camera& c) {
             const std::vector<double> d = c.Distortion();
             return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(
                 d.data(), static_cast<Eigen::Index>(d.size())));
           }, "Distortion coefficients in OpenCV's order (what cv2.projectPoints takes).")
      .def("project", [](const Camera& c, py::handle points) {
             Array p = PointsInCam(points);
             const py::ssize_t n = p.shape(0);
             Array out = NewArray({n, 2});
             const double* x = p.data();
             double* px = out.mutable_data();
             {
               py::gil_scoped_release release;
               for (py::ssize_t i = 0; i < n; ++i) {
                 ImgFromCamWithModel(c.model, c.params.data(), x + 3 * i, px + 2 * i);
               }
             }
             return out;
           }, py::arg("points_in_cam"), R"doc(
Pixels (N, 2) of points (N, 3) in the camera frame (metres). Every point must be
finite and in front of the camera (z > 0); otherwise ValueError naming the row.)doc")
      .def("project_jacobian", [](const Camera& c, py::handle points, bool params) {
             Array p = PointsInCam(points);
             const py::ssize_t n = p.shape(0);
             const py::ssize_t np = static_cast<py::ssize_t>(c.params.size());
             Array px = NewArray({n, 2});
             Array d_point = NewArray({n, 2, 3});
             Array d_params = NewArray({params ? n : 0, 2, np});
             const double* x = p.data();
             double* o = px.mutable_data();
             double* dx = d_point.mutable_data();
             double* dp = params ? d_params.mutable_data() : nullptr;
             {
               py::gil_scoped_release release;
               for (py::ssize_t i = 0; i < n; ++i) {
                 ProjectWithJacobians(c, x + 3 * i, o + 2 * i, dx + 6 * i,
                                      dp ? dp + 2 * np * i : nullptr);
               }
             }
             if (!params) return py::make_tuple(px, d_point);
             return py::make_tuple(px, d_point, d_params);
           }, py::arg("points_in_cam"), py::arg("params") = false, R"doc(
Pixels (N, 2) and their exact derivatives (automatic differentiation through the
model): d pixel / d point_in_cam (N, 2, 3), pixels per metre, and with params=True
also d pixel / d params (N, 2, P) in the order of `params`.)doc")
      .def("unproject", [](const Camera& c, py::handle pixels) {
             Array p = AsArray(pixels, "pixels", {-1, 2}, "(N, 2)");
             RequireFinite(p, "pixels");
             const py::ssize_t n = p.shape(0);
             Array out = NewArray({n, 2});
             py::array_t<bool> valid(n);
             const double* u = p.data();
             double* o = out.mutable_data();
             bool* v = valid.mutable_data();
             {
               py::gil_scoped_release release;
               for (py::ssize_t i = 0; i < n; ++i) {
                 const auto xy = c.CamFromImg(Eigen::Vector2d(u[2 * i], u[2 * i + 1]));
                 v[i] = xy.has_value();
                 o[2 * i] = xy ? xy->x() : 0.0;
                 o[2 * i + 1] = xy ? xy->y() : 0.0;
               }
             }
             return py::make_tuple(out, valid);
           }, py::arg("pixels"), R"doc(
Undistorted normalised coordinates (X/Z, Y/Z), (N, 2), of the rays through pixels
(N, 2), and a validity mask (N,): False (and the row zero) where the distortion
cannot be inverted (outside the region where the model is monotonic). Damped Newton,
converged to better than 1e-9 px.)doc")
      .def("is_inside", [](const Camera& c, py::handle pixels, double margin) {
             Array p = AsArray(pixels, "pixels", {-1, 2}, "(N, 2)");
             py::array_t<bool> inside(p.shape(0));
             for (py::ssize_t i = 0; i < p.shape(0); ++i) {
               inside.mutable_data()[i] =
                   c.IsInside(Eigen::Vector2d(p.data()[2 * i], p.data()[2 * i + 1]), margin);
             }
             return inside;
           }, py::arg("pixels"), py::arg("margin") = 0.0,
           "True where a pixel lies inside the image with `margin` pixels to spare.")
      .def("check", &Camera::Check,
           "Raises BadInputError when the parameters are invalid or not finite.")
      .def(py::pickle([](const Camera& c) {
             return py::make_tuple(std::string(CameraModelName(c.model)), c.width, c.height,
                                   c.params);
           }, [](py::tuple t) {
             Camera c;
             c.model = ModelByName(t[0].cast<std::string>());
             c.width = t[1].cast<int>();
             c.height = t[2].cast<int>();
             c.params = t[3].cast<std::vector<double>>();
             return c;
           }))
      .def("__repr__", &CameraRepr);
}

}  // namespace hoikit::python
