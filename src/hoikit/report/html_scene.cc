// The 3D scene's data and section (html_sections.h); web/report/scene.js draws it.
#include <algorithm>
#include <string>

#include "hoikit/report/html_sections.h"
#include "hoikit/report/html_text.h"
#include "hoikit/report/report_values.h"

namespace hoikit {
namespace {

using nlohmann::json;

json Panels(const MarkerMap& map, const std::string& part) {
  json panels = json::array();
  for (const Marker& m : map) {
    if (m.part != part) continue;
    json quad = json::array();
    for (const Eigen::Vector3d& c : m.corners_in_body) {
      for (int k = 0; k < 3; ++k) quad.push_back(c[k]);
    }
    panels.push_back(std::move(quad));
  }
  return panels;
}

// box_from_body per step; a fingertip's is box_from_object * object_from_finger.
json Poses(const PoseSequence& poses, const std::string& part,
           const PoseSequence* box_from_object) {
  json out = json::object();
  for (const auto& [key, pose] : poses.poses) {
    if (key.second != part) continue;
    Rigid3d box_from_body = pose;
    if (box_from_object != nullptr) {
      const Rigid3d* object = box_from_object->Find(key.first);
      if (object == nullptr) continue;
      box_from_body = *object * pose;
    }
    out[std::to_string(key.first)] = RowMajorJson(box_from_body.ToMatrix4());
  }
  return out;
}

json Cameras(const RigFile& rig, bool truth) {
  json out = json::array();
  for (const RigCamera& c : rig.rig.cameras) {
    out.push_back({{"name", c.name},
                   {"box_from_cam", RowMajorJson(c.cam_from_rig.Inverse().ToMatrix4())},
                   {"fx", c.camera.fx()},
                   {"fy", c.camera.fy()},
                   {"cx", c.camera.cx()},
                   {"cy", c.camera.cy()},
                   {"width", c.camera.width},
                   {"height", c.camera.height},
                   {"truth", truth}});
  }
  return out;
}

}  // namespace

json SceneJson(const SessionReportData& d) {
  json scene = {{"cameras", json::array()},
                {"box_panels", json::array()},
                {"steps", json::array()},
                {"bodies", json::array()},
                {"contacts", json::object()}};
  if (d.rig)
    scene["cameras"] = Cameras(*d.rig, false);
  else if (d.true_rig)
    scene["cameras"] = Cameras(*d.true_rig, true);
  else if (d.hands.rig)
    scene["cameras"] = Cameras(*d.hands.rig, false);
  scene["hands"] = HandsSceneJson(d.hands);
  if (d.box_markers) scene["box_panels"] = Panels(*d.box_markers, "");
  const int steps = d.spec ? d.spec->num_steps : 0;
  for (int s = 0; s < steps; ++s) scene["steps"].push_back(s);
  if (steps == 0) {
    for (const std::int64_t frame : HandsSceneFrames(d.hands))
      scene["steps"].push_back(frame);
  }
  const PoseSequence* object = d.object_poses ? &*d.object_poses.value : nullptr;
  const PoseSequence* true_object =
      d.true_object_poses ? &*d.true_object_poses.value : nullptr;
  if (d.object_markers && (object || true_object)) {
    json body = {{"name", "object"}, {"panels", Panels(*d.object_markers, "")}};
    body["poses"] = object ? Poses(*object, "", nullptr) : json::object();
    body["true_poses"] = true_object ? Poses(*true_object, "", nullptr) : json::object();
    scene["bodies"].push_back(std::move(body));
  }
  if (d.fingertip_markers && d.spec) {
    for (const std::string& finger : d.spec->fingertips) {
      json body = {{"name", finger}, {"panels", Panels(*d.fingertip_markers, finger)}};
      body["poses"] = object && d.fingertip_poses
                          ? Poses(*d.fingertip_poses, finger, object)
                          : json::object();
      body["true_poses"] = true_object && d.true_fingertip_poses
                               ? Poses(*d.true_fingertip_poses, finger, true_object)
                               : json::object();
      scene["bodies"].push_back(std::move(body));
    }
  }
  // Contacts: the tracked point with the sensor's force along the inward normal.
  if (d.contacts && object) {
    for (const ContactRow& c : *d.contacts) {
      const Rigid3d* box_from_object = object->Find(c.step);
      if (box_from_object == nullptr) continue;
      double force_n = 0.0;
      if (d.forces) {
        for (std::size_t row = 0; row < d.forces->steps.size(); ++row) {
          const auto& fingers = d.forces->fingers;
          if (d.forces->steps[row].step == c.step &&
              std::find(fingers.begin(), fingers.end(), c.finger) != fingers.end())
            force_n = d.forces->Force(row, c.finger);
        }
      }
      const Eigen::Vector3d p = *box_from_object * c.point_in_object;
      const Eigen::Vector3d f =
          box_from_object->rotation * (c.normal_in_object * force_n);
      scene["contacts"][std::to_string(c.step)].push_back(
          {{"finger", c.finger},
           {"point", {p.x(), p.y(), p.z()}},
           {"force", {f.x(), f.y(), f.z()}}});
    }
  }
  return scene;
}

std::string SceneSection(const SessionReportData& d) {
  const json scene = SceneJson(d);
  if (scene["cameras"].empty() && scene["bodies"].empty() &&
      scene["hands"]["frames"].empty()) {
    return HtmlAbsentSection("scene", "3D scene",
                             "no camera poses and no tracked bodies: " + d.rig.absent);
  }
  std::string text = scene.dump();
  // The JSON sits in a <script> element: "</" must not end it early.
  for (std::size_t at = text.find("</"); at != std::string::npos;
       at = text.find("</", at))
    text.replace(at, 2, "<\\/");
  return HtmlSection(
      "scene", "3D scene",
      "<p>Drag to orbit, wheel to zoom. Solid: the session's results; thin grey: ground "
      "truth. Orange arrows: contact forces (1 cm per N). Hands: the triangulated "
      "keypoints' bones (left green, right blue; the truth grey) and the fitted meshes."
      "</p>"
      "<div class=\"scene-controls\"><button id=\"scene-play\">play</button>"
      "<input id=\"scene-step\" type=\"range\" min=\"0\" max=\"" +
          std::to_string(std::max<std::size_t>(scene["steps"].size(), 1) - 1) +
          "\" value=\"0\"><span id=\"scene-step-label\">step 0</span></div>"
          "<div id=\"scene-view\"><canvas id=\"scene-canvas\" width=\"900\" "
          "height=\"560\"></canvas><div id=\"scene-labels\"></div></div>\n"
          "<script type=\"application/json\" id=\"scene-data\">" +
          text + "</script>\n");
}

}  // namespace hoikit
