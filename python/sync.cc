// sync/synchronise.h: multi-camera frame synchronisation by timestamps (seed 003 B.2).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "arrays.h"
#include "hoikit/sync/synchronise.h"
#include "options.h"

namespace hoikit::python {

void BindSync(py::module_& m) {
  py::class_<SyncOptions>(m, "SyncOptions")
      .def(py::init<>())
      .def_readwrite("tolerance", &SyncOptions::tolerance, "seconds")
      .def_readwrite("reference", &SyncOptions::reference)
      .def_readwrite("mode_halfwidth", &SyncOptions::mode_halfwidth, "seconds")
      .def_readwrite("estimate_offsets", &SyncOptions::estimate_offsets);
  py::class_<StreamSync>(m, "StreamSync")
      .def_readonly("camera", &StreamSync::camera)
      .def_readonly("out_of_order", &StreamSync::out_of_order)
      .def_readonly("offset", &StreamSync::offset, "seconds, t_camera = t_reference + offset")
      .def_readonly("offset_from_event", &StreamSync::offset_from_event)
      .def_readonly("num_frames", &StreamSync::num_frames)
      .def_readonly("matched", &StreamSync::matched)
      .def_readonly("dropped", &StreamSync::dropped)
      .def_readonly("missing", &StreamSync::missing)
      .def_readonly("max_mismatch", &StreamSync::max_mismatch, "seconds")
      .def_readonly("mean_mismatch", &StreamSync::mean_mismatch, "seconds")
      .def("__repr__", [](py::object self) {
        return ReprOf(self, "StreamSync", {"camera", "offset", "num_frames", "matched",
                                           "dropped", "missing", "max_mismatch"});
      });
  py::class_<SyncResult>(m, "SyncResult")
      .def_readonly("streams", &SyncResult::streams)
      .def_property_readonly("row_time", [](const SyncResult& r) {
        return py::array_t<double>(r.row_time.size(), r.row_time.data());
      }, "(R,) seconds, reference clock")
      .def_property_readonly("row_frames", [](const SyncResult& r) {
        const py::ssize_t rows = r.row_frames.size();
        const py::ssize_t streams = r.streams.size();
        py::array_t<std::int64_t> out({rows, streams});
        for (py::ssize_t i = 0; i < rows; ++i) {
          for (py::ssize_t s = 0; s < streams; ++s) out.mutable_at(i, s) = r.row_frames[i][s];
        }
        return out;
      }, "(R, S) frame numbers, -1 where a stream has no frame in the row")
      .def_readonly("reference", &SyncResult::reference)
      .def_readonly("frame_period", &SyncResult::frame_period, "seconds")
      .def_readonly("period_ambiguous", &SyncResult::period_ambiguous)
      .def("__repr__", [](const SyncResult& r) {
        return "SyncResult(rows=" + std::to_string(r.row_time.size()) +
               ", streams=" + std::to_string(r.streams.size()) +
               ", frame_period=" + std::to_string(r.frame_period) +
               ", period_ambiguous=" + (r.period_ambiguous ? "True" : "False") + ")";
      });

  m.def("synchronise", [](std::vector<py::object> times, py::object frames,
                          py::object cameras, py::object event_times, py::kwargs kwargs) {
          const auto options = OptionsFromKwargs<SyncOptions>(kwargs);
          std::vector<FrameTimes> streams(times.size());
          for (std::size_t s = 0; s < times.size(); ++s) {
            const std::string name = "times[" + std::to_string(s) + "]";
            Array t = AsArray(times[s], name.c_str(), {-1}, "(N,)");
            RequireFinite(t, name.c_str());
            streams[s].t.assign(t.data(), t.data() + t.shape(0));
            if (!frames.is_none()) {
              streams[s].frames = frames.cast<std::vector<std::vector<std::int64_t>>>().at(s);
            } else {
              for (py::ssize_t i = 0; i < t.shape(0); ++i) streams[s].frames.push_back(i);
            }
            streams[s].camera = cameras.is_none() ? "stream" + std::to_string(s)
                                                  : cameras.cast<std::vector<std::string>>().at(s);
          }
          std::vector<std::optional<double>> events;
          if (!event_times.is_none()) events = event_times.cast<std::vector<std::optional<double>>>();
          py::gil_scoped_release release;
          return Synchronise(std::move(streams), events, options);
        }, py::arg("times"), py::arg("frames") = py::none(), py::arg("cameras") = py::none(),
        py::arg("event_times") = py::none(), R"doc(
Matches the frames of several cameras by their timestamps (seed 003 B.2). times: one
(N_s,) array per stream, seconds in that camera's clock; frames: their frame numbers
(default 0..N_s-1); cameras: names; event_times: per stream the time of a shared event
(a flash) in its clock, or None. Each camera's constant offset is estimated (the
densest window of frame differences); every reference frame is a row. Keywords:
SyncOptions (tolerance=0.017 s, reference=0, mode_halfwidth=0, estimate_offsets=True).
BadInputError when there are no streams, the reference has fewer than two frames, or
frames and times differ in length.)doc");
}

}  // namespace hoikit::python
