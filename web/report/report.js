// The hoikit report page's self-check (src/hoikit/report/html_report.h). Loaded
// first, so that it records every later script error; when the page has loaded it
// checks that every chart drew its marks and that the 3D view shows one frustum per
// camera and drew pixels (and, when the data has hands at the first step, their bones
// and meshes), and writes the outcome into #selfcheck:
//   data-status="ok" | "fail", data-charts="drawn/total", data-cameras, data-errors,
//   data-hand-bones, data-hand-triangles,
//   and a line of text with the failures.
(function () {
  "use strict";
  var errors = [];
  window.addEventListener("error", function (e) {
    errors.push(String(e.message || e.type) + (e.filename ? " at line " + e.lineno : ""));
  });
  window.addEventListener("unhandledrejection", function (e) {
    errors.push("unhandled rejection: " + String(e.reason));
  });
  var consoleError = console.error;
  console.error = function () {
    errors.push("console.error: " + Array.prototype.join.call(arguments, " "));
    consoleError.apply(console, arguments);
  };

  function checkCharts(failures) {
    var charts = document.querySelectorAll("svg.chart");
    var drawn = 0;
    charts.forEach(function (svg) {
      var want = Number(svg.getAttribute("data-marks"));
      var got = svg.querySelectorAll(".mark").length;
      var box = svg.getBoundingClientRect();
      var ok = want > 0 && got === want && box.width > 0 && box.height > 0;
      if (ok) drawn += 1;
      else failures.push("chart " + svg.getAttribute("data-chart") + ": " + got + "/" +
                         want + " marks");
    });
    return { drawn: drawn, total: charts.length };
  }

  function checkScene(failures) {
    var data = document.getElementById("scene-data");
    if (!data) return { cameras: 0, pixels: 0 };
    var want = JSON.parse(data.textContent).cameras.length;
    var scene = window.hoikitScene;
    if (!scene) {
      failures.push("3D view did not start");
      return { cameras: 0, pixels: 0 };
    }
    var pixels = scene.litPixels();
    if (scene.frusta !== want) failures.push("3D view: " + scene.frusta + "/" + want + " frusta");
    if (scene.labels !== want) failures.push("3D view: " + scene.labels + "/" + want + " labels");
    if (!(pixels > 0)) failures.push("3D view drew nothing");
    if (scene.expectedHandBones && !(scene.handBones > 0))
      failures.push("3D view: no hand bones at the first step");
    if (scene.expectedHandMeshes && !(scene.handTriangles > 0))
      failures.push("3D view: no hand mesh at the first step");
    return { cameras: scene.frusta, pixels: pixels, handBones: scene.handBones,
             handTriangles: scene.handTriangles };
  }

  window.addEventListener("load", function () {
    var failures = [];
    var charts = { drawn: 0, total: 0 }, scene = { cameras: 0, pixels: 0 };
    try {
      charts = checkCharts(failures);
      scene = checkScene(failures);
    } catch (e) {
      errors.push("self-check: " + e);
    }
    failures = failures.concat(errors);
    var out = document.getElementById("selfcheck");
    out.setAttribute("data-status", failures.length === 0 ? "ok" : "fail");
    out.setAttribute("data-charts", charts.drawn + "/" + charts.total);
    out.setAttribute("data-cameras", String(scene.cameras));
    out.setAttribute("data-pixels", String(scene.pixels));
    out.setAttribute("data-errors", String(errors.length));
    out.setAttribute("data-hand-bones", String(scene.handBones || 0));
    out.setAttribute("data-hand-triangles", String(scene.handTriangles || 0));
    out.textContent = (failures.length === 0 ? "self-check ok" : "self-check failed: " +
                       failures.join("; ")) + " (" + charts.drawn + "/" + charts.total +
                      " charts, " + scene.cameras + " cameras, " + errors.length +
                      " script errors)";
  });
})();
