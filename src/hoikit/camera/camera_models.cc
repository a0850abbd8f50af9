#include "hoikit/camera/camera_models.h"

namespace hoikit {

std::string_view CameraModelName(CameraModel model) {
  switch (model) {
    case CameraModel::kOpenCV:
      return OpenCVModel::kName;
    case CameraModel::kOpenCVRational:
      return OpenCVRationalModel::kName;
    case CameraModel::kFisheye:
      return FisheyeModel::kName;
  }
  return "unknown";
}

bool ParseCameraModel(std::string_view name, CameraModel* model) {
  for (CameraModel m :
       {CameraModel::kOpenCV, CameraModel::kOpenCVRational, CameraModel::kFisheye}) {
    if (name == CameraModelName(m)) {
      *model = m;
      return true;
    }
  }
  return false;
}

}  // namespace hoikit
