// The bound hand model (hand.cc's HandModel), shared with the hand fit's binding.
#pragma once

#include <memory>

#include "hoikit/hand/mesh_model.h"
#include "hoikit/hand/mesh_skinning.h"

namespace hoikit::python {

// A model with the pose space its hand_pose values are in.
struct PyHandModel {
  std::shared_ptr<const HandMeshModel> model;
  HandPoseSpace space;
};

}  // namespace hoikit::python
