// The image task of an exercise page: the student's PPM or PNG compared offline with the
// correction's image, as `raysteps compare` compares them (src/class/compare.rs): a pixel
// differs when a channel is more than one 8-bit step off; each differing pixel is classed;
// each classic mistake's image, rendered by raysteps and held by the page, is named only
// when it is the student's on at least 99 % of the pixels and on more pixels than the
// correct image. Nothing leaves the computer: the file is read by the page itself.
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("raysteps-image").textContent);
  const t = data.strings;
  const W = data.width, H = data.height, N = W * H;
  const bytes = (b64) => Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
  const reference = bytes(data.reference);
  const objects = bytes(data.objects); // 255: the background
  const mistakes = data.mistakes.map((m) => ({ ...m, rgb: bytes(m.rgb) }));
  const result = document.getElementById("result");
  const say = (key, pairs) => {
    let s = t[key] || "";
    for (const [k, v] of Object.entries(pairs || {})) s = s.split(k).join(String(v));
    return s;
  };
  const paragraph = (text, bold) => {
    const p = document.createElement("p");
    if (bold) {
      const b = document.createElement("strong");
      b.textContent = text;
      p.appendChild(b);
    } else p.textContent = text;
    result.appendChild(p);
    return p;
  };

  // PPM P3 or P6: the header's numbers after whitespace and comments.
  function readPpm(buf) {
    let at = 2, line = 1;
    const blank = () => {
      while (at < buf.length) {
        const c = buf[at];
        if (c === 35) { while (at < buf.length && buf[at] !== 10) at++; }
        else if (c === 32 || c === 9 || c === 10 || c === 13 || c === 11 || c === 12) { if (c === 10) line++; at++; }
        else break;
      }
    };
    const number = () => {
      blank();
      let v = 0, digits = 0;
      while (at < buf.length && buf[at] >= 48 && buf[at] <= 57) { v = v * 10 + buf[at] - 48; at++; digits++; }
      if (digits === 0) throw new Error(at >= buf.length ? say("image_task_truncated") : say("image_task_malformed", { LINE: line }));
      return v;
    };
    const binary = buf[1] === 54;
    const w = number(), h = number(), max = number();
    if (w * h > 4096 * 4096) throw new Error(say("image_task_size", { SIZE: w + " × " + h }));
    if (max < 1 || max > 65535) throw new Error(say("image_task_malformed", { LINE: line }));
    const rgb = new Uint8Array(w * h * 3);
    const scale = (v) => Math.floor((v * 255 + Math.floor(max / 2)) / max);
    if (binary) {
      at++;
      const size = max < 256 ? 1 : 2;
      if (buf.length - at < w * h * 3 * size) throw new Error(say("image_task_truncated"));
      for (let k = 0; k < w * h * 3; k++) {
        const v = size === 1 ? buf[at + k] : buf[at + 2 * k] * 256 + buf[at + 2 * k + 1];
        if (v > max) throw new Error(say("image_task_malformed", { LINE: line }));
        rgb[k] = scale(v);
      }
    } else {
      for (let k = 0; k < w * h * 3; k++) {
        const v = number();
        if (v > max) throw new Error(say("image_task_malformed", { LINE: line }));
        rgb[k] = scale(v);
      }
    }
    return { w, h, rgb };
  }

  // PNG (or any image the browser decodes), its pixels without colour management.
  async function readPicture(file) {
    const bitmap = await createImageBitmap(file, { colorSpaceConversion: "none", premultiplyAlpha: "none" });
    const canvas = document.createElement("canvas");
    canvas.width = bitmap.width;
    canvas.height = bitmap.height;
    const g = canvas.getContext("2d");
    g.drawImage(bitmap, 0, 0);
    const rgba = g.getImageData(0, 0, bitmap.width, bitmap.height).data;
    const rgb = new Uint8Array(bitmap.width * bitmap.height * 3);
    for (let i = 0; i < bitmap.width * bitmap.height; i++) {
      rgb[3 * i] = rgba[4 * i]; rgb[3 * i + 1] = rgba[4 * i + 1]; rgb[3 * i + 2] = rgba[4 * i + 2];
    }
    return { w: bitmap.width, h: bitmap.height, rgb };
  }

  const agrees = (a, i, b, j) =>
    Math.abs(a[i] - b[j]) <= data.tolerance && Math.abs(a[i + 1] - b[j + 1]) <= data.tolerance &&
    Math.abs(a[i + 2] - b[j + 2]) <= data.tolerance;
  const black = new Uint8Array(3);

  function classOf(student, i) {
    const seen = objects[i], dark = agrees(student, 3 * i, black, 0);
    if ((seen === 255 && !dark) || (seen !== 255 && dark)) return "background";
    const x = i % W, y = Math.floor(i / W), r = data.neighbourhood;
    for (let dy = -r; dy <= r; dy++) {
      for (let dx = -r; dx <= r; dx++) {
        const qx = x + dx, qy = y + dy;
        if (qx < 0 || qy < 0 || qx >= W || qy >= H) continue;
        const q = qy * W + qx;
        if (objects[q] !== seen && agrees(student, 3 * i, reference, 3 * q)) return "another_object";
      }
    }
    return "other_colour";
  }

  function draw(rgb, scale) {
    const canvas = document.createElement("canvas");
    canvas.width = W; canvas.height = H;
    canvas.style.width = W * scale + "px";
    canvas.style.imageRendering = "pixelated";
    const g = canvas.getContext("2d");
    const image = g.createImageData(W, H);
    for (let i = 0; i < N; i++) {
      image.data.set([rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2], 255], 4 * i);
    }
    g.putImageData(image, 0, 0);
    return canvas;
  }

  function compare(student) {
    const classes = { background: 0, another_object: 0, other_colour: 0 };
    const classOfPixel = new Array(N).fill(null);
    const max = [0, 0, 0], sum = [0, 0, 0];
    let differing = 0, largest = null;
    for (let i = 0; i < N; i++) {
      const d = [0, 1, 2].map((k) => Math.abs(reference[3 * i + k] - student[3 * i + k]));
      for (let k = 0; k < 3; k++) max[k] = Math.max(max[k], d[k]);
      if (agrees(reference, 3 * i, student, 3 * i)) continue;
      differing++;
      for (let k = 0; k < 3; k++) sum[k] += d[k];
      const most = Math.max(...d);
      if (largest === null || most > largest.most) largest = { most, i };
      const c = classOf(student, i);
      classes[c]++;
      classOfPixel[i] = c;
    }
    const correct = N - differing;
    const fits = mistakes.map((m) => {
      let explained = 0;
      for (let i = 0; i < N; i++) {
        if (agrees(student, 3 * i, m.rgb, 3 * i) || (m.or_reference && agrees(student, 3 * i, reference, 3 * i))) explained++;
      }
      return { name: m.name, text: m.text, explained };
    });
    const threshold = Math.ceil(data.explains * N);
    let named = null;
    fits.forEach((f, k) => {
      if (differing > 0 && f.explained >= threshold && f.explained > correct &&
          (named === null || f.explained > fits[named].explained)) named = k;
    });
    return { classes, classOfPixel, max, mean: sum.map((s) => (differing ? s / differing : 0)), differing, correct, fits, named, largest };
  }

  function show(student) {
    result.textContent = "";
    if (data.silhouettes) paragraph(say("compare_silhouettes"));
    const c = compare(student);
    const decimal = (x) => (data.decimal_comma ? x.toFixed(1).replace(".", ",") : x.toFixed(1));
    const percent = (n) => decimal(100 * n / N);
    if (c.differing === 0) paragraph(say("compare_same", { PIXELS: N, WIDTH: W, HEIGHT: H }));
    else {
      paragraph(say("compare_differ", { DIFFERING: c.differing, PIXELS: N, WIDTH: W, HEIGHT: H, PERCENT: percent(c.differing) }));
      const table = document.createElement("table");
      for (const key of ["background", "another_object", "other_colour"]) {
        const row = table.insertRow();
        row.insertCell().textContent = say("compare_class_" + key);
        row.insertCell().textContent = c.classes[key];
      }
      result.appendChild(table);
      const triple = (v) => "(" + v.join(data.decimal_comma ? " ; " : ", ") + ")";
      paragraph(say("compare_difference", { MAX: triple(c.max), MEAN: triple(c.mean.map(decimal)) }));
    }
    // The correction's image, the student's, and the differing pixels in colour by class.
    const colours = { background: [64, 140, 255], another_object: [242, 64, 230], other_colour: [255, 89, 26] };
    const diff = new Uint8Array(3 * N);
    for (let i = 0; i < N; i++) {
      const k = c.classOfPixel[i];
      if (k === null) {
        const luma = 0.299 * reference[3 * i] + 0.587 * reference[3 * i + 1] + 0.114 * reference[3 * i + 2];
        diff.fill(Math.floor(40 + 0.35 * luma), 3 * i, 3 * i + 3);
      } else {
        const most = Math.max(...[0, 1, 2].map((j) => Math.abs(reference[3 * i + j] - student[3 * i + j])));
        const strength = 0.45 + 0.55 * most / 255;
        diff.set(colours[k].map((v) => Math.floor(v * strength + 0.5)), 3 * i);
      }
    }
    const scale = Math.max(1, Math.floor(320 / Math.max(W, H)));
    const figure = document.createElement("div");
    figure.className = "sides";
    figure.append(draw(reference, scale), draw(student, scale), draw(diff, scale));
    result.appendChild(figure);
    paragraph(say("compare_legend"));
    const heading = document.createElement("h2");
    heading.textContent = say("compare_mistakes");
    result.appendChild(heading);
    paragraph(say("compare_mistakes_intro", { PERCENT: Math.round(data.explains * 100), CORRECT: c.correct }));
    const table = document.createElement("table");
    for (const [k, f] of c.fits.entries()) {
      const row = table.insertRow();
      row.insertCell().textContent = f.text;
      row.insertCell().textContent = f.explained + " (" + percent(f.explained) + " %)";
      row.insertCell().textContent = k === c.named ? say("image_task_named") : "";
    }
    result.appendChild(table);
    if (c.named !== null) {
      const f = c.fits[c.named];
      paragraph(say("compare_verdict", { MISTAKE: f.text, EXPLAINED: f.explained, PIXELS: N, PERCENT: percent(f.explained), CORRECT: c.correct }).split("**").join(""), true);
    } else paragraph(say(c.differing === 0 ? "compare_verdict_same" : "compare_verdict_none_page"), true);
    if (c.largest !== null) {
      const i = c.largest.i, hex = (a, j) => "#" + [0, 1, 2].map((k) => a[j + k].toString(16).padStart(2, "0")).join("");
      const rgb = (a, j) => "(" + [a[j], a[j + 1], a[j + 2]].join(", ") + "), " + hex(a, j);
      paragraph(say("image_task_largest", { COLUMN: i % W, ROW: Math.floor(i / W), EXPECTED: rgb(reference, 3 * i), STUDENT: rgb(student, 3 * i) }));
    }
    result.dataset.differing = String(c.differing);
    result.dataset.named = c.named === null ? "" : c.fits[c.named].name;
    result.dataset.done = "true";
  }

  // The file given through the input, or dropped anywhere on the page.
  document.getElementById("image").addEventListener("change", (event) => take(event.target.files[0]));
  document.addEventListener("dragover", (event) => event.preventDefault());
  document.addEventListener("drop", (event) => {
    event.preventDefault();
    take(event.dataTransfer && event.dataTransfer.files[0]);
  });

  async function take(file) {
    if (!file) return;
    result.textContent = "";
    delete result.dataset.done;
    try {
      if (file.size > 64 * 1024 * 1024) throw new Error(say("image_task_unreadable"));
      const buf = new Uint8Array(await file.arrayBuffer());
      const ppm = buf[0] === 80 && (buf[1] === 51 || buf[1] === 54);
      const img = ppm ? readPpm(buf) : await readPicture(file).catch(() => { throw new Error(say("image_task_unreadable")); });
      if (img.w !== W || img.h !== H) throw new Error(say("image_task_wrong_size", { SIZE: img.w + " × " + img.h, WIDTH: W, HEIGHT: H }));
      if (data.silhouettes) {
        // No light: an object wherever a pixel is not black.
        for (let i = 0; i < N; i++) {
          const lit = img.rgb[3 * i] > data.tolerance || img.rgb[3 * i + 1] > data.tolerance || img.rgb[3 * i + 2] > data.tolerance;
          img.rgb.fill(lit ? 255 : 0, 3 * i, 3 * i + 3);
        }
      }
      show(img.rgb);
    } catch (e) {
      paragraph(e.message).className = "error";
      result.dataset.error = e.message;
      result.dataset.done = "true";
    }
  }
})();
