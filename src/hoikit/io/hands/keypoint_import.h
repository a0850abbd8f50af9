// Conversion of other tools' 2D hand keypoints into hoikit's KeypointFrame (written as
// keypoints_jsonl.h), one camera at a time, left and right hands kept apart. The 21
// keypoints of MediaPipe, OpenPose and COCO-WholeBody share one order (DESIGN.md
// "Hand keypoints"), so no re-ordering is needed.
//
//  MediaPipe: per frame an object in the Tasks form {"hand_landmarks": [[{x, y, z}
//    x21] ...], "handedness": [[{"category_name": "Right", "score": s}] ...],
//    "hand_world_landmarks": ...} or the Solutions form (MessageToDict)
//    {"multi_hand_landmarks": [{"landmark": [...]}], "multi_handedness":
//    [{"classification": [{"label": "Right", "score": s}]}],
//    "multi_hand_world_landmarks": ...}; a file holds one object, an array of them or
//    JSON lines. Landmarks are normalised to the image ([0, 1] from the left/top edge),
//    so pixel = x * width - 0.5 (OpenCV centres); keypoint scores are the handedness
//    score (MediaPipe has none per landmark). Frame: "frame" / "frame_index" or the
//    record's position; time: "timestamp_ms" when present. MediaPipe labels hands as
//    if the image were mirrored (selfie view); swap_handedness corrects that.
//  OpenPose: per frame {"people": [{"hand_left_keypoints_2d": [x, y, c] x 21,
//    "hand_right_keypoints_2d": ...}]} (a folder of *_keypoints.json); c = 0 is not
//    detected; a hand with no detected keypoint is absent.
//  COCO-WholeBody / MMPose: a COCO-WholeBody file ({"annotations": [{"image_id",
//    "lefthand_kpts", "righthand_kpts", ...}]}: v = 0 not labelled, else score 1), COCO
//    results ([{"image_id", "keypoints": 133 x 3, "score"}]), or MMPose predictions
//    (instances {"keypoints": [[x, y]...], "keypoint_scores": [...]} per image, or
//    [{"frame_id", "instances"}] / {"instance_info": ...} per video). 133 keypoints
//    are whole-body (left hand 91-111, right 112-132); 21 are one hand whose side must
//    be given.
// A keypoint outside the image (x or y below -0.5, or beyond the image size when it
// is known) is the detector's extrapolation: it is kept as not detected (score 0).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hoikit/hand/keypoints.h"
#include "hoikit/io/base/json_documents.h"

namespace hoikit {

enum class KeypointFormat { kMediaPipe, kOpenPose, kCocoWholeBody };
// Parses "mediapipe", "openpose", "coco-wholebody" (or "mmpose"); false otherwise.
bool ParseKeypointFormat(std::string_view name, KeypointFormat* format);

struct KeypointImportOptions {
  std::string camera;  // written into every frame
  // Image size in pixels: needed by MediaPipe's normalised landmarks.
  int image_width = 0;
  int image_height = 0;
  // Swap left and right (MediaPipe on non-mirrored images).
  bool swap_handedness = false;
  // The side of single-hand (21-keypoint) MMPose predictions.
  std::optional<HandSide> side;
};

struct KeypointImport {
  std::vector<KeypointFrame> frames;  // sorted by frame number
  bool has_time = false;              // frames carry times (MediaPipe timestamp_ms)
  std::vector<LineIssue> skipped;     // records that could not be read, and why
  int num_hands = 0;
  int num_outside_image = 0;  // keypoints outside the image, marked not detected
};

// Throws Error(kUsage) when an option the format needs is missing (image size for
// MediaPipe, side for single-hand MMPose predictions).
KeypointImport ImportKeypoints(const JsonDocuments& documents, KeypointFormat format,
                               const KeypointImportOptions& options);

}  // namespace hoikit
