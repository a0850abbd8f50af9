// The hoikit report's 3D view: a small WebGL viewer of the scene JSON that
// src/hoikit/report/html_scene.cc writes (box-frame metres, z up). Camera frusta
// with their names, the box's marker panels, the object and fingertips at the chosen
// step (results solid, ground truth grey), contact forces as arrows, the hands'
// triangulated keypoints (bones) and fitted meshes per frame. Drag orbits,
// the wheel zooms, the slider and play/pause choose the step. It sets
// window.hoikitScene = {frusta, labels, litPixels()} for the page's self-check.
(function () {
  "use strict";
  var dataElement = document.getElementById("scene-data");
  var canvas = document.getElementById("scene-canvas");
  if (!dataElement || !canvas) return;
  var scene = JSON.parse(dataElement.textContent);
  var gl = canvas.getContext("webgl", { preserveDrawingBuffer: true, antialias: true });
  if (!gl) throw new Error("the 3D view needs WebGL");

  var BACKGROUND = [0.97, 0.97, 0.98];
  var BODY_COLOURS = [[0.85, 0.45, 0.1], [0.1, 0.5, 0.8], [0.2, 0.65, 0.3],
                      [0.75, 0.2, 0.6], [0.55, 0.35, 0.2], [0.4, 0.4, 0.8]];

  // --- small linear algebra (column-major 4x4 as WebGL wants) ---
  function apply(rowMajor, p) {  // a row-major 16-list transform applied to a point
    var m = rowMajor;
    return [m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3],
            m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7],
            m[8] * p[0] + m[9] * p[1] + m[10] * p[2] + m[11]];
  }
  function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
  function cross(a, b) {
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  }
  function normalise(a) {
    var n = Math.hypot(a[0], a[1], a[2]) || 1;
    return [a[0] / n, a[1] / n, a[2] / n];
  }
  function multiply(a, b) {
    var out = new Array(16);
    for (var c = 0; c < 4; c++) {
      for (var r = 0; r < 4; r++) {
        var s = 0;
        for (var k = 0; k < 4; k++) s += a[k * 4 + r] * b[c * 4 + k];
        out[c * 4 + r] = s;
      }
    }
    return out;
  }
  function perspective(fovy, aspect, near, far) {
    var f = 1 / Math.tan(fovy / 2), d = near - far;
    return [f / aspect, 0, 0, 0, 0, f, 0, 0, 0, 0, (far + near) / d, -1,
            0, 0, 2 * far * near / d, 0];
  }
  function lookAt(eye, target, up) {
    var z = normalise(sub(eye, target)), x = normalise(cross(up, z)), y = cross(z, x);
    return [x[0], y[0], z[0], 0, x[1], y[1], z[1], 0, x[2], y[2], z[2], 0,
            -(x[0] * eye[0] + x[1] * eye[1] + x[2] * eye[2]),
            -(y[0] * eye[0] + y[1] * eye[1] + y[2] * eye[2]),
            -(z[0] * eye[0] + z[1] * eye[1] + z[2] * eye[2]), 1];
  }

  // --- the scene's extent, for the orbit and the frusta's size ---
  // The cameras sit inside the box, looking at the object: the view frames them (and
  // the bodies), and the box's panels are drawn faint around them.
  var points = [];
  scene.cameras.forEach(function (c) { points.push(apply(c.box_from_cam, [0, 0, 0])); });
  scene.bodies.forEach(function (b) {
    Object.keys(b.poses).forEach(function (k) { points.push(apply(b.poses[k], [0, 0, 0])); });
  });
  var hands = scene.hands || { bones: [], frames: {}, true_frames: {}, meshes: {},
                                mesh_faces: {} };
  var handPoints = [];
  Object.keys(hands.frames).forEach(function (k) {
    hands.frames[k].forEach(function (hand) {
      hand.points.forEach(function (p) { if (p) handPoints.push(p); });
    });
  });
  points = points.concat(handPoints);
  if (points.length < 2) {
    scene.box_panels.forEach(function (q) { points.push([q[0], q[1], q[2]]); });
  }
  if (points.length === 0) points.push([0, 0, 0]);
  var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  points.forEach(function (p) {
    for (var k = 0; k < 3; k++) { lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]); }
  });
  var target = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
  var extent = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 0.1);
  var view = { yaw: 0.8, pitch: 0.6, distance: 1.8 * extent };
  // With hands, the view looks at them (a rig is metres, a hand 0.2 m): centred on
  // their points, closer in, with smaller frusta and axes.
  var detail = 1;
  if (handPoints.length > 0) {
    var hlo = [Infinity, Infinity, Infinity], hhi = [-Infinity, -Infinity, -Infinity];
    handPoints.forEach(function (p) {
      for (var k = 0; k < 3; k++) { hlo[k] = Math.min(hlo[k], p[k]); hhi[k] = Math.max(hhi[k], p[k]); }
    });
    var handExtent = Math.max(hhi[0] - hlo[0], hhi[1] - hlo[1], hhi[2] - hlo[2], 0.05);
    target = [(hlo[0] + hhi[0]) / 2, (hlo[1] + hhi[1]) / 2, (hlo[2] + hhi[2]) / 2];
    view.distance = Math.min(1.8 * extent, Math.max(0.3 * extent, 2.5 * handExtent));
    detail = 0.45;
  }

  // --- geometry: lines and triangles with a colour per vertex ---
  function Geometry() { this.lines = []; this.triangles = []; this.faint = []; }
  Geometry.prototype.line = function (a, b, c) {
    this.lines.push(a[0], a[1], a[2], c[0], c[1], c[2], b[0], b[1], b[2], c[0], c[1], c[2]);
  };
  Geometry.prototype.quad = function (q, colour, outline, faint) {  // 4 corners
    var t = faint ? this.faint : this.triangles;
    [0, 1, 2, 0, 2, 3].forEach(function (i) {
      t.push(q[i][0], q[i][1], q[i][2], colour[0], colour[1], colour[2]);
    });
    for (var i = 0; i < 4; i++) this.line(q[i], q[(i + 1) % 4], outline);
  };
  function corners(panel, pose) {
    var q = [];
    for (var i = 0; i < 4; i++) {
      var p = [panel[3 * i], panel[3 * i + 1], panel[3 * i + 2]];
      q.push(pose ? apply(pose, p) : p);
    }
    return q;
  }

  var frusta = 0;
  function addCameras(g) {
    frusta = 0;
    var depth = 0.18 * detail * extent;
    scene.cameras.forEach(function (c) {
      var colour = c.truth ? [0.5, 0.5, 0.5] : [0.15, 0.15, 0.45];
      var centre = apply(c.box_from_cam, [0, 0, 0]);
      var image = [[0, 0], [c.width, 0], [c.width, c.height], [0, c.height]].map(function (uv) {
        return apply(c.box_from_cam, [(uv[0] - c.cx) / c.fx * depth,
                                      (uv[1] - c.cy) / c.fy * depth, depth]);
      });
      for (var i = 0; i < 4; i++) {
        g.line(centre, image[i], colour);
        g.line(image[i], image[(i + 1) % 4], colour);
      }
      // A tick on the image's top edge shows which way is up in the image.
      var top = apply(c.box_from_cam, [0, -c.cy / c.fy * depth * 1.25, depth]);
      g.line(image[0], top, colour);
      g.line(image[1], top, colour);
      frusta += 1;
    });
  }

  function addStep(g, step) {
    scene.bodies.forEach(function (body, b) {
      var colour = BODY_COLOURS[b % BODY_COLOURS.length];
      var pose = body.poses[String(step)], truth = body.true_poses[String(step)];
      body.panels.forEach(function (panel) {
        if (pose) g.quad(corners(panel, pose), colour, [0.1, 0.1, 0.1]);
        if (truth) {
          var q = corners(panel, truth);
          for (var i = 0; i < 4; i++) g.line(q[i], q[(i + 1) % 4], [0.6, 0.6, 0.6]);
        }
      });
    });
    (scene.contacts[String(step)] || []).forEach(function (c) {
      var p = c.point, f = c.force, s = 0.01;  // metres per newton
      g.line([p[0] - s * f[0], p[1] - s * f[1], p[2] - s * f[2]], p, [0.95, 0.5, 0.0]);
    });
  }

  // Hands: bones as lines (left green, right blue, the truth grey), fitted meshes as
  // triangles.
  var SIDE_COLOURS = { left: [0.1, 0.6, 0.25], right: [0.15, 0.35, 0.85] };
  var MESH_COLOURS = { left: [0.35, 0.75, 0.45], right: [0.4, 0.55, 0.95] };
  var handBones = 0, handTriangles = 0;
  function addBones(g, list, truth) {
    (list || []).forEach(function (hand) {
      var colour = truth ? [0.6, 0.6, 0.6] : SIDE_COLOURS[hand.side];
      hands.bones.forEach(function (b) {
        var a = hand.points[b[0]], c = hand.points[b[1]];
        if (!a || !c) return;
        g.line(a, c, colour);
        if (!truth) handBones += 1;
      });
    });
  }
  function addHands(g, step) {
    handBones = 0;
    handTriangles = 0;
    addBones(g, hands.frames[String(step)], false);
    addBones(g, hands.true_frames[String(step)], true);
    (hands.meshes[String(step)] || []).forEach(function (mesh) {
      var v = mesh.vertices, f = hands.mesh_faces[mesh.side] || [];
      var base = MESH_COLOURS[mesh.side];
      for (var i = 0; i + 2 < f.length; i += 3) {
        var c = [0, 1, 2].map(function (k) {
          var j = 3 * f[i + k];
          return [v[j], v[j + 1], v[j + 2]];
        });
        // Flat shading: brighter where the face looks along the light (from above).
        var n = normalise(cross(sub(c[1], c[0]), sub(c[2], c[0])));
        var lit = 0.45 + 0.55 * Math.abs(0.3 * n[0] + 0.4 * n[1] + 0.87 * n[2]);
        for (var k = 0; k < 3; k++) {
          g.triangles.push(c[k][0], c[k][1], c[k][2], base[0] * lit, base[1] * lit,
                           base[2] * lit);
        }
        handTriangles += 1;
      }
    });
  }

  function build(step) {
    var g = new Geometry();
    scene.box_panels.forEach(function (panel) {
      g.quad(corners(panel, null), [0.55, 0.55, 0.6], [0.75, 0.75, 0.78], true);
    });
    addCameras(g);
    addStep(g, step);
    addHands(g, step);
    var axis = 0.25 * detail * extent;  // box frame axes: x red, y green, z blue
    g.line([0, 0, 0], [axis, 0, 0], [0.9, 0, 0]);
    g.line([0, 0, 0], [0, axis, 0], [0, 0.7, 0]);
    g.line([0, 0, 0], [0, 0, axis], [0, 0, 0.9]);
    return g;
  }

  // --- WebGL program ---
  function shader(type, source) {
    var s = gl.createShader(type);
    gl.shaderSource(s, source);
    gl.compileShader(s);
    if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
    return s;
  }
  var program = gl.createProgram();
  gl.attachShader(program, shader(gl.VERTEX_SHADER,
      "attribute vec3 position; attribute vec3 colour; uniform mat4 mvp; varying vec3 v;" +
      "void main() { v = colour; gl_Position = mvp * vec4(position, 1.0); }"));
  gl.attachShader(program, shader(gl.FRAGMENT_SHADER,
      "precision mediump float; varying vec3 v; uniform float alpha;" +
      "void main() { gl_FragColor = vec4(v, alpha); }"));
  gl.linkProgram(program);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(program));
  gl.useProgram(program);
  var attributes = { position: gl.getAttribLocation(program, "position"),
                     colour: gl.getAttribLocation(program, "colour") };
  var mvpLocation = gl.getUniformLocation(program, "mvp");
  var alphaLocation = gl.getUniformLocation(program, "alpha");
  var lineBuffer = gl.createBuffer(), triangleBuffer = gl.createBuffer();
  var faintBuffer = gl.createBuffer();
  var counts = { lines: 0, triangles: 0, faint: 0 };

  function upload(step) {
    var g = build(step);
    gl.bindBuffer(gl.ARRAY_BUFFER, lineBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(g.lines), gl.STATIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, triangleBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(g.triangles), gl.STATIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, faintBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(g.faint), gl.STATIC_DRAW);
    counts.faint = g.faint.length / 6;
    counts.lines = g.lines.length / 6;
    counts.triangles = g.triangles.length / 6;
  }

  function eye() {
    var cp = Math.cos(view.pitch);
    return [target[0] + view.distance * cp * Math.cos(view.yaw),
            target[1] + view.distance * cp * Math.sin(view.yaw),
            target[2] + view.distance * Math.sin(view.pitch)];
  }
  function viewProjection() {
    return multiply(perspective(0.8, canvas.width / canvas.height, 0.01 * extent,
                                20 * extent), lookAt(eye(), target, [0, 0, 1]));
  }

  function drawBuffer(buffer, mode, count, alpha) {
    if (count === 0) return;
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.enableVertexAttribArray(attributes.position);
    gl.enableVertexAttribArray(attributes.colour);
    gl.vertexAttribPointer(attributes.position, 3, gl.FLOAT, false, 24, 0);
    gl.vertexAttribPointer(attributes.colour, 3, gl.FLOAT, false, 24, 12);
    gl.uniform1f(alphaLocation, alpha);
    gl.drawArrays(mode, 0, count);
  }

  var labels = document.getElementById("scene-labels");
  var labelSpans = scene.cameras.map(function (c) {
    var span = document.createElement("span");
    span.textContent = c.name + (c.truth ? " (truth)" : "");
    labels.appendChild(span);
    return span;
  });

  function placeLabels(mvp) {
    scene.cameras.forEach(function (c, i) {
      var p = apply(c.box_from_cam, [0, 0, 0]);
      var x = mvp[0] * p[0] + mvp[4] * p[1] + mvp[8] * p[2] + mvp[12];
      var y = mvp[1] * p[0] + mvp[5] * p[1] + mvp[9] * p[2] + mvp[13];
      var w = mvp[3] * p[0] + mvp[7] * p[1] + mvp[11] * p[2] + mvp[15];
      labelSpans[i].style.display = w > 0 ? "" : "none";
      labelSpans[i].style.left = ((x / w + 1) / 2 * canvas.width + 4) + "px";
      labelSpans[i].style.top = ((1 - y / w) / 2 * canvas.height - 14) + "px";
    });
  }

  function draw() {
    gl.viewport(0, 0, canvas.width, canvas.height);
    gl.clearColor(BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    gl.enable(gl.BLEND);
    gl.blendFunc(gl.SRC_ALPHA, gl.ONE_MINUS_SRC_ALPHA);
    var mvp = viewProjection();
    gl.uniformMatrix4fv(mvpLocation, false, new Float32Array(mvp));
    drawBuffer(triangleBuffer, gl.TRIANGLES, counts.triangles, 0.75);
    drawBuffer(lineBuffer, gl.LINES, counts.lines, 1.0);
    gl.depthMask(false);  // the box's panels: see-through, hiding nothing
    drawBuffer(faintBuffer, gl.TRIANGLES, counts.faint, 0.12);
    gl.depthMask(true);
    placeLabels(mvp);
  }

  // --- controls ---
  var slider = document.getElementById("scene-step");
  var stepLabel = document.getElementById("scene-step-label");
  var playButton = document.getElementById("scene-play");
  function showStep(index) {
    var step = scene.steps.length ? scene.steps[index] : 0;
    slider.value = String(index);
    stepLabel.textContent = "step " + step;
    upload(step);
    draw();
  }
  slider.addEventListener("input", function () { showStep(Number(slider.value)); });
  var timer = null;
  playButton.addEventListener("click", function () {
    if (timer) {
      clearInterval(timer);
      timer = null;
      playButton.textContent = "play";
      return;
    }
    playButton.textContent = "pause";
    timer = setInterval(function () {
      showStep((Number(slider.value) + 1) % Math.max(scene.steps.length, 1));
    }, 600);
  });
  var drag = null;
  canvas.addEventListener("mousedown", function (e) { drag = [e.clientX, e.clientY]; });
  window.addEventListener("mouseup", function () { drag = null; });
  window.addEventListener("mousemove", function (e) {
    if (!drag) return;
    view.yaw -= (e.clientX - drag[0]) * 0.01;
    view.pitch = Math.max(-1.5, Math.min(1.5, view.pitch + (e.clientY - drag[1]) * 0.01));
    drag = [e.clientX, e.clientY];
    draw();
  });
  canvas.addEventListener("wheel", function (e) {
    e.preventDefault();
    view.distance *= Math.exp(e.deltaY * 0.001);
    draw();
  }, { passive: false });

  showStep(0);

  window.hoikitScene = {
    frusta: frusta,
    labels: labelSpans.length,
    // The hands drawn at the first step: bones of triangulated keypoints, mesh
    // triangles; and how many the data holds there.
    handBones: handBones,
    handTriangles: handTriangles,
    expectedHandBones: (hands.frames[String(scene.steps.length ? scene.steps[0] : 0)] ||
                        []).length > 0,
    expectedHandMeshes: (hands.meshes[String(scene.steps.length ? scene.steps[0] : 0)] ||
                         []).length > 0,
    // Pixels of the canvas that are not the background: the view drew something.
    litPixels: function () {
      var w = canvas.width, h = canvas.height, pixels = new Uint8Array(w * h * 4), n = 0;
      gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      var bg = BACKGROUND.map(function (v) { return Math.round(v * 255); });
      for (var i = 0; i < pixels.length; i += 4) {
        if (Math.abs(pixels[i] - bg[0]) + Math.abs(pixels[i + 1] - bg[1]) +
            Math.abs(pixels[i + 2] - bg[2]) > 12) n++;
      }
      return n;
    }
  };
})();
