// A user's own ONNX hand network run through OpenCV DNN and mapped into hoikit's hand
// mesh model (hand/mesh_model.h, hand/mesh_skinning.h): e.g. seed 002's HMR, whose 58
// outputs are MANO's 48 pose values (axis-angles, global rotation first, then the 15
// joints in MANO's order, radians) and 10 shape values, or a network that outputs 21
// keypoints. Its spec file: io/handover/hand_network_spec_json.h.
//
// Input: an axis-aligned square crop (HandCropOfBox) resized to width x height, channels
// in `bgr` order, (v - mean[c]) / std[c] of the 8-bit value v, NCHW float32 (as
// detect/keypoint_network.h). The values of `outputs` (the network's first output when
// empty) are concatenated in that order; `size` is their total count, checked against
// the network when it is loaded.
//
// MANO outputs. pose_offset .. +48 and shape_offset .. +shape_size index the
// concatenation; the pose is MANO's full pose with the hand pose as 45 axis-angle values
// (no PCA), added to the model's hands_mean unless `flat_hand_mean`. The global rotation
// is taken as the rotation from the model frame to the camera's (OpenCV axes: x right,
// y down, z forward), as HMR-style networks predict it.
//  - With camera_offset (3 values s, tx, ty: the weak-perspective camera of HMR, a model
//    point X seen at s (X_xy + (tx, ty)) in crop coordinates in [-1, 1] over the crop's
//    side b pixels) and a camera model, the hand is placed in the camera frame: the
//    translation T = (tx + 2 (c_x - ppx) / (s b), ty + 2 (c_y - ppy) / (s b), 2 f / (s
//    b)) for the crop's centre c and the camera's focal length f (the mean of fx, fy) and
//    principal point; the model's origin then projects where the weak-perspective camera
//    puts it, exactly (the model's z = 0 plane, up to perspective elsewhere). Distortion
//    is ignored (the crop's centre should not be far off the principal point of a
//    strongly distorted lens). in_camera = true.
//  - Without either, the hand is root-relative: translated so that its wrist keypoint is
//    at the origin (axes still the camera's). in_camera = false.
// Left hands with MANO outputs (`mirror_left`, HMR's and HaMeR's convention: the network
// is trained on right hands): the crop is flipped horizontally, the network's right hand
// is mirrored to the left model (every axis-angle (x, -y, -z), tx -> -tx), which for a
// left model that mirrors the right one (hoikit's stand-in; MANO's approximately) is the
// mirror image of the right hand in the camera's x.
//
// Keypoint outputs: keypoint_dims 3: 21 x 3 metres (offset .. +63) in `mano_order`
// (MANO's 16 joints then the tips thumb .. pinky, mano_layout.h) or hoikit's
// (MediaPipe's) order, made root-relative like MANO's; keypoint_dims 2: 21 x 2 crop
// coordinates, normalised to [0, 1] or in input pixels, mapped to image pixels. No model
// fit: keypoint outputs give no MANO parameters.
#pragma once

#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <memory>
#include <opencv2/dnn.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hoikit/camera/camera.h"
#include "hoikit/detect/crop_region.h"
#include "hoikit/hand/mesh_skinning.h"

namespace hoikit {

enum class HandNetworkOutput { kMano, kKeypoints };

struct HandNetworkSpec {
  std::string source;           // the spec's file, named in errors ("" = not from a file)
  std::filesystem::path model;  // the ONNX file (the spec file's "model")
  int width = 224;              // input tensor, pixels
  int height = 224;
  bool bgr = false;
  std::array<double, 3> mean = {0.0, 0.0, 0.0};       // per channel, 0..255 units
  std::array<double, 3> std = {255.0, 255.0, 255.0};  // per channel (> 0)
  double box_scale = 2.0;  // the crop's side = this x the hand box's longer side

  std::vector<std::string> outputs;  // concatenated in order; empty: the first output
  int size = 58;                     // total values of `outputs`
  HandNetworkOutput type = HandNetworkOutput::kMano;
  // kMano
  int pose_offset = 0;
  int shape_offset = 48;
  int shape_size = 10;     // <= the model's shape directions; the rest are 0
  int camera_offset = -1;  // s, tx, ty; -1: none
  bool flat_hand_mean = true;
  bool mirror_left = true;
  // kKeypoints
  int keypoint_offset = 0;
  int keypoint_dims = 3;    // 3: metres; 2: crop coordinates
  bool mano_order = false;  // 3D: MANO-21 order instead of hoikit's
  bool normalised = true;   // 2D: [0, 1] of the crop, or input pixels

  // Throws hoikit::Error (kBadInput, file = source, field = the spec's key, e.g.
  // "output.shape_offset") for a value out of range or a block that does not fit in
  // `size`.
  void Check() const;
};

// The left and right hand models (index 0, 1).
using HandMeshModelPair = std::array<std::shared_ptr<const HandMeshModel>, 2>;

struct HandNetworkResult {
  HandSide side = HandSide::kRight;
  HandNetworkOutput type = HandNetworkOutput::kMano;
  // kMano: the pose and shape for `side`'s model (after the mirroring of a left hand),
  // the pose space they are in, and the translation (metres).
  Eigen::Matrix<double, kMeshFullPoseDims, 1> full_pose =
      Eigen::Matrix<double, kMeshFullPoseDims, 1>::Zero();  // as given, radians
  Eigen::VectorXd shape;                                    // the model's num_shape()
  HandPoseSpace space;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  bool in_camera = false;  // keypoints in the camera frame, else wrist at the origin
  // 3D keypoints, hoikit's order, metres (kMano, and kKeypoints with 3 dims).
  std::optional<std::array<Eigen::Vector3d, kNumHandKeypoints>> keypoints;
  // kKeypoints with 2 dims: image pixels.
  std::optional<std::array<Eigen::Vector2d, kNumHandKeypoints>> pixels;

  // kMano: the parameters as the forward pass takes them.
  HandMeshParameters Parameters() const;
};

// The square unrotated crop of side box_scale x the longer side of the pixel box
// [x0, x1] x [y0, y1], centred on it.
CropRegion HandCropOfBox(const Eigen::Vector2d& min_px, const Eigen::Vector2d& max_px,
                         double box_scale);

// Maps the network's concatenated output (spec.size values) for the crop `region` into
// the hand model of `side`. The camera is used when the spec has a camera_offset (may
// be null otherwise; with a camera_offset and no camera: root-relative). Throws
// Error(kBadInput) naming spec.source for a weak-perspective scale s <= 0 or values
// that are not finite.
HandNetworkResult HandFromNetworkOutput(const std::vector<float>& values,
                                        const HandNetworkSpec& spec,
                                        const HandMeshModelPair& models, HandSide side,
                                        const CropRegion& region, const Camera* camera);

class HandNetwork {
 public:
  // Loads spec.model and runs it once on a blank input: an input size the network does
  // not take, an output name it lacks, or outputs of another total size than spec.size
  // is Error(kBadInput) naming the spec file and its key ("input.width", "output.names",
  // "output.size") and the model file. The models' shape count must hold shape_size.
  HandNetwork(const HandNetworkSpec& spec, HandMeshModelPair models);

  // The hand of side `side` in `region` (square, unrotated: HandCropOfBox) of `rgb`
  // (8-bit, 3 channels, RGB order).
  HandNetworkResult Run(const cv::Mat& rgb, const CropRegion& region, HandSide side,
                        const Camera* camera);

  const HandNetworkSpec& spec() const { return spec_; }
  const HandMeshModelPair& models() const { return models_; }

 private:
  std::vector<float> Forward(const cv::Mat& blob);

  HandNetworkSpec spec_;
  HandMeshModelPair models_;
  cv::dnn::Net net_;
};

}  // namespace hoikit
