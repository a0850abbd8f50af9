// The geometric ("deep network") ranging of seed 000: the traditional similar-triangle
// ranging of its refs [21, 22] and the camera-pose ranging of §3.2 (Eq. 7-14).
//
// Frames. The world frame W is the interaction space in front of the device, with the
// axes of the OpenCV camera frame of an untilted camera: x right, y down, z forward
// (from the lens towards the user). The device reports world_from_cam as intrinsic z-y-x
// Euler angles (the yaw-pitch-roll convention (1) of §3.2); Eq. 7-8 turn them into the
// extrinsic x-y-z angles (convention (2)) from which the ranging takes
//   alpha: rotation of the camera about the world x axis ("pitch" in §3.2; positive
//          turns the optical axis upwards, since y points down),
//   beta:  rotation about the world y axis ("yaw"; positive turns the axis right).
// geometry/rotation.h calls the angle about x "roll" and about y "pitch"; the two
// namings meet only in CameraAnglesFromDevice.
//
// Interpretation of Eq. 9-14 (the paper's Fig. 3-4 draw a camera at height H looking
// down at a target on the ground; it does not say what H is for a hand in the air). We
// read H as the *longitudinal* distance that stage 1 (SNN or similar triangles) gives:
// the distance from the lens to the hand's frontal plane, perpendicular to the world
// forward axis, because both stage-1 methods are calibrated on a palm held straight in
// front of the device. The hand then lies in that plane, offset by d (vertically) and
// d1 (horizontally) from the forward axis. In Fig. 3 the ray to the target makes the
// angle alpha + phi with the plane, so d = H / tan(alpha + phi) (Eq. 9, 11); for our
// frontal plane the angle between ray and plane is pi/2 - (phi - alpha) with phi the
// image-plane angle below the optical axis (Eq. 10), i.e. d = H tan(phi - alpha), and
// likewise d1 = H tan(phi1 + beta) (Eq. 12-14). The hand-to-lens distance combines the
// three: D = sqrt(H² + d² + d1²). Treating the vertical and horizontal angles
// separately is the paper's approximation (exact when one of them is zero).
#pragma once

#include <Eigen/Core>

#include "hoikit/geometry/rotation.h"

namespace hoikit {

struct CameraAngles {
  double alpha = 0.0;  // radians, about world x (positive: optical axis up)
  double beta = 0.0;   // radians, about world y (positive: optical axis right)
};

// Eq. 7-8: device orientation (intrinsic z-y-x) → extrinsic x-y-z → (alpha, beta).
CameraAngles CameraAnglesFromDevice(const EulerIntrinsicZYX& world_from_cam);

// Similar triangles (ref [21]): distance = f · L / l, with L the physical length
// (metres), l its image length (pixels) and f the focal length (pixels).
double SimilarTriangleDistance(double physical_length, double pixel_length, double focal);

// Ref [22]'s pitch correction for a target facing the world forward axis seen by a
// camera pitched by alpha: the target's vertical extent appears foreshortened by
// cos(alpha); for a palm triangle with edges in all directions the mean edge loses
// about half of it, so the image length is divided by (1 + cos alpha) / 2.
double PitchCorrectedDistance(double physical_length, double pixel_length, double focal,
                              double alpha);

// Eq. 11 as printed: d = H / tan(alpha + atan(h / f)), angles from the target plane.
double PaperOffset(double height, double angle, double image_offset, double focal);

struct CameraPoseRange {
  double longitudinal = 0.0;  // H, metres
  double d = 0.0;             // vertical offset (down positive), metres (Eq. 11)
  double d1 = 0.0;            // horizontal offset (right positive), metres (Eq. 14)
  double distance = 0.0;      // sqrt(H² + d² + d1²), metres
};

// Camera-pose ranging (§3.2): `longitudinal` from stage 1, `image_offset` the palm's
// undistorted pixel position minus the principal point (x right, y down).
CameraPoseRange CameraPoseRanging(double longitudinal,
                                  const Eigen::Vector2d& image_offset,
                                  const Eigen::Vector2d& focal_xy,
                                  const CameraAngles& angles);

}  // namespace hoikit
