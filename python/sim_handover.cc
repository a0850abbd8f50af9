// The handover world (sim/handover_world.h) as arrays, one sequence per call: the
// scene (camera, objects with their sizes), and per frame the ground truth (true
// state and gate, palm, gripper, contact, every object's pose, true image box and
// visibility) and whether the depth frame was delivered. The detectors' simulated
// reports and the depth images themselves are not returned.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "arrays.h"
#include "hoikit/sim/handover_world.h"
#include "options.h"

namespace hoikit::python {
namespace {

void BindHandoverOptions(py::module_& m) {
  using D = HandoverDetectorOptions;
  py::class_<D>(m, "HandoverDetectorOptions", "sim/handover_detector.h's detector model.")
      .def(py::init<>())
      .def_readwrite("hand", &D::hand)
      .def_readwrite("hand_miss_probability", &D::hand_miss_probability)
      .def_readwrite("hand_box_pad", &D::hand_box_pad)
      .def_readwrite("box_noise", &D::box_noise)
      .def_readwrite("object_miss_probability", &D::object_miss_probability)
      .def_readwrite("min_visible_fraction", &D::min_visible_fraction)
      .def_readwrite("keypoint_noise", &D::keypoint_noise, "fraction of the box diagonal")
      .def_readwrite("outlier_probability", &D::outlier_probability)
      .def_readwrite("hidden_depth_m", &D::hidden_depth_m, "metres behind the seen surface");
  using O = HandoverWorldOptions;
  py::class_<O>(m, "HandoverWorldOptions", "sim/handover_world.h's options (SI units).")
      .def(py::init<>())
      .def_readwrite("seed", &O::seed)
      .def_readwrite("sequences", &O::sequences)
      .def_readwrite("fps", &O::fps)
      .def_readwrite("distractors", &O::distractors)
      .def_readwrite("target_classes", &O::target_classes, "sequence i: [i % size]")
      .def_readwrite("depth_drop_probability", &O::depth_drop_probability)
      .def_readwrite("contact_margin_m", &O::contact_margin_m, "the true gate's reach, metres")
      .def_readwrite("detector", &O::detector);
}

Array Matrices(const std::vector<Rigid3d>& poses, py::ssize_t f, py::ssize_t o) {
  Array out = NewArray({f, o, 4, 4});
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out.mutable_data() + 16 * i) =
        poses[i].ToMatrix4();
  }
  return out;
}

}  // namespace

void BindSimHandover(py::module_& m) {
  BindHandoverOptions(m);
  m.def("handover_world", [](int sequence, py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<HandoverWorldOptions>(
              kwargs, {{"detector_", "detector"}});
          if (sequence < 0 || sequence >= options.sequences) {
            throw py::value_error("sequence: expected 0 .. sequences-1, got " +
                                  std::to_string(sequence));
          }
          std::vector<HandoverSimFrame> frames;
          std::vector<bool> delivered;
          HandoverSequenceInfo info;
          {
            py::gil_scoped_release release;
            info = SimulateHandoverSequence(options, sequence, [&](HandoverSimFrame&& f) {
              delivered.push_back(f.depth.has_value());
              f.depth.reset();  // keep only whether it was delivered
              frames.push_back(std::move(f));
            });
          }
          const py::ssize_t f = static_cast<py::ssize_t>(frames.size());
          const py::ssize_t o = static_cast<py::ssize_t>(info.scene.objects.size());
          Array t = NewArray({f}), palm = NewArray({f, 3}), gripper = NewArray({f, 3});
          Array distance = NewArray({f}), gap = NewArray({f}), boxes = NewArray({f, o, 4});
          py::array_t<bool> hand_visible(f), contact(f), visible({f, o}), depth(f);
          py::array_t<std::int32_t> target(f);
          py::list state, gate;
          std::vector<Rigid3d> poses;
          for (py::ssize_t i = 0; i < f; ++i) {
            const HandoverSimFrame& fr = frames[i];
            t.mutable_data()[i] = fr.t;
            Eigen::Map<Eigen::Vector3d>(palm.mutable_data() + 3 * i) = fr.palm_in_cam;
            Eigen::Map<Eigen::Vector3d>(gripper.mutable_data() + 3 * i) = fr.gripper_in_cam;
            distance.mutable_data()[i] = fr.hand_object_distance_m;
            gap.mutable_data()[i] = fr.hand_object_gap_m;
            hand_visible.mutable_data()[i] = fr.hand_visible;
            contact.mutable_data()[i] = fr.contact;
            depth.mutable_data()[i] = delivered[i];
            target.mutable_data()[i] = fr.target;
            state.append(std::string(HandoverStateName(fr.state)));
            gate.append(std::string(GateDecisionName(fr.gate)));
            for (py::ssize_t j = 0; j < o; ++j) {
              const HandoverSimObject& so = fr.objects[j];
              double* b = boxes.mutable_data() + (i * o + j) * 4;
              b[0] = so.box.x0, b[1] = so.box.y0, b[2] = so.box.x1, b[3] = so.box.y1;
              visible.mutable_data()[i * o + j] = so.visible;
              poses.push_back(so.cam_from_object);
            }
          }
          Array sizes = NewArray({o, 3});
          py::list classes, ids;
          for (py::ssize_t j = 0; j < o; ++j) {
            Eigen::Map<Eigen::Vector3d>(sizes.mutable_data() + 3 * j) = info.scene.objects[j].size_m;
            classes.append(info.scene.objects[j].class_name);
            ids.append(info.scene.objects[j].id);
          }
          py::dict d;
          d["name"] = info.name;
          d["target_class"] = info.target_class;
          d["camera"] = info.scene.camera;
          d["object_ids"] = ids;
          d["object_classes"] = classes;
          d["object_size_m"] = sizes;
          d["t"] = t;
          d["state"] = state;
          d["gate"] = gate;
          d["target"] = target;
          d["hand_visible"] = hand_visible;
          d["palm_in_cam"] = palm;
          d["hand_object_distance_m"] = distance;
          d["hand_object_gap_m"] = gap;
          d["gripper_in_cam"] = gripper;
          d["contact"] = contact;
          d["depth_delivered"] = depth;
          d["cam_from_object"] = Matrices(poses, f, o);
          d["object_boxes"] = boxes;
          d["object_visible"] = visible;
          return Namespace(d);
        }, py::arg("sequence") = 0, R"doc(
One simulated handover sequence (sim/handover_world.h, deterministic in seed and
sequence) with its ground truth: gate hand_object while some hand keypoint is within
contact_margin_m of the target's box, hand_only while the palm is in view, else
no_hand; state: the handover tracker's rules on the true quantities, filter off.
Camera frame (x right, y down, z forward), metres, seconds. Keywords:
HandoverWorldOptions (seed=0, sequences=3, fps=30, distractors=3, target_classes=
['cup', 'bottle', 'box', 'mug', 'can'], depth_drop_probability=0.01,
contact_margin_m=0.02); detector_* the HandoverDetectorOptions. Returns a namespace:
name, target_class, camera, object_ids, object_classes, object_size_m (O, 3) (object 0
is the target), and per frame (F): t, state, gate, target (0 while hand_object, else
-1), hand_visible, palm_in_cam (F, 3), hand_object_distance_m (palm to the nearest
object centre), hand_object_gap_m (nearest hand keypoint to the target's box),
gripper_in_cam (F, 3), contact, depth_delivered (False: a dropped depth frame),
cam_from_object (F, O, 4, 4), object_boxes (F, O, 4)
true image boxes x0, y0, x1, y1 in pixels, object_visible (F, O).)doc");
}

}  // namespace hoikit::python
