// kille web: one websocket; JSON messages both ways, camera and depth images as binary frames.
"use strict";
const kille = (window.kille = { frames: 0, fps: 0, latencies: [], states: 0, errors: [], turns: [], answered: [], feedback: [] });
const $ = (id) => document.getElementById(id);
const SVG = "http://www.w3.org/2000/svg";
let socket = null, nextId = 1, overlay = null, grounding = null, selected = null;
const pending = new Map();

function connect() {
  socket = new WebSocket(`${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws`);
  socket.binaryType = "arraybuffer";
  socket.onopen = () => status("connected", "ok");
  socket.onclose = () => { status("disconnected — retrying", "down"); setTimeout(connect, 1000); };
  socket.onmessage = (event) =>
    typeof event.data === "string" ? receive(JSON.parse(event.data)) : image(event.data);
}

function send(message) {
  if (!socket || socket.readyState !== WebSocket.OPEN) return error({ message: "not connected to the agent" });
  message.id = nextId++;
  pending.set(message.id, performance.now());
  socket.send(JSON.stringify(message));
  return message.id;
}

function status(text, kind) { $("status").textContent = text; $("status").className = `status ${kind}`; }

// ---------------------------------------------------------------- images
const shown = { C: null, D: null };
function image(buffer) {
  const channel = String.fromCharCode(new Uint8Array(buffer, 0, 1)[0]);
  const url = URL.createObjectURL(new Blob([buffer.slice(1)], { type: "image/jpeg" }));
  const element = channel === "C" ? $("camera") : $("depth");
  element.onload = () => {
    if (shown[channel]) URL.revokeObjectURL(shown[channel]);
    shown[channel] = url;
    if (channel === "C") kille.frames += 1;
  };
  element.src = url;
}
let counted = 0;
setInterval(() => { kille.fps = kille.frames - counted; counted = kille.frames; $("fps").textContent = `${kille.fps} fps`; }, 1000);

// ---------------------------------------------------------------- messages
function receive(message) {
  const handlers = { state, overlay: drawOverlay, grounding: drawGrounding, turn, feedback, notice, error, done: () => {} };
  (handlers[message.type] || (() => {}))(message);
  if (message.request != null && message.type !== "turn") { pending.delete(message.request); kille.answered.push(message.request); }
  if (message.type === "state") {
    if (message.views) message.views.forEach(receive);
  }
}

function turn(message) {
  const started = pending.get(message.request);
  if (message.user !== null) line({ speaker: "user", text: message.user, act: message.act, probability: message.act_probability, nbest: message.nbest });
  message.replies.forEach((text) => line({ speaker: "kille", text, act: message.action, probability: message.action_probability }));
  if (started !== undefined) {
    pending.delete(message.request);
    kille.latencies.push(performance.now() - started);
  }
  kille.turns.push(message);
}

// said while the words are typed, before the utterance ends ("I do not see any purple object.")
function feedback(message) { kille.feedback.push(message.text); line(message); }

function notice(message) { flash(message.message, "#2e7d32"); }
function error(message) { kille.errors.push(message.message); flash(message.message, "#c62828"); }
function flash(text, colour) {
  const div = document.createElement("div");
  div.textContent = text;
  div.style.background = colour;
  $("errors").appendChild(div);
  setTimeout(() => div.remove(), 6000);
}

// ---------------------------------------------------------------- dialogue
function line(entry) {
  const li = document.createElement("li");
  const early = entry.heard != null; // said before the utterance ended
  li.className = entry.speaker + (early ? " early" : "");
  const act = entry.act ? `${entry.act}${entry.probability != null ? ` (${entry.probability.toFixed(2)})` : ""}` : "";
  li.innerHTML = `<span class="act"></span><b></b> <span class="text"></span>`;
  li.querySelector(".act").textContent = act;
  li.querySelector("b").textContent = entry.speaker === "user" ? "you:" : "kille:";
  li.querySelector(".text").textContent = entry.text;
  if (early) li.insertAdjacentHTML("beforeend", `<span class="heard-so-far"></span>`);
  if (early) li.querySelector(".heard-so-far").textContent = ` (while you typed “${entry.heard} …”)`;
  if (entry.nbest) { // a recogniser's n-best list: each hypothesis with its probability
    const list = document.createElement("ul");
    list.className = "nbest";
    for (const [text, p] of entry.nbest) {
      const item = document.createElement("li");
      item.appendChild(bar(text, p));
      if (text === entry.text) item.className = "heard";
      list.appendChild(item);
    }
    li.appendChild(list);
  }
  $("dialogue").appendChild(li);
  $("dialogue").scrollTop = $("dialogue").scrollHeight;
}

function state(message) {
  kille.states += 1;
  kille.state = message;
  $("dialogue").textContent = "";
  message.dialogue.forEach(line);
  drawVariables(message.variables);
  drawCategories(message.categories);
  drawRelations(message.relations);
  drawScene(message.scene);
  if (document.activeElement !== $("backend")) $("backend").value = message.backend;
  if (message.memory && !$("save-dir").value) $("save-dir").value = message.memory;
}

function drawVariables(variables) {
  const box = $("variables");
  box.textContent = "";
  for (const variable of variables) {
    const div = document.createElement("div");
    div.className = "var";
    div.dataset.name = variable.name;
    const name = document.createElement("div");
    name.className = "name";
    name.textContent = variable.name;
    div.appendChild(name);
    if (variable.kind === "categorical") {
      for (const [value, p] of variable.values) div.appendChild(bar(value, p));
    } else {
      const summary = document.createElement("div");
      const fmt = (x) => (x == null ? "?" : Number(x).toPrecision(3));
      summary.textContent = variable.describe || `mean ${fmt(variable.mean)}, sd ${fmt(variable.sd)}, ${fmt(variable.min)}…${fmt(variable.max)} (${variable.samples} samples)`;
      div.appendChild(summary);
      if (variable.histogram) {
        const hist = document.createElement("div");
        hist.className = "histogram";
        const top = Math.max(...variable.histogram.map(([, c]) => c), 1e-9);
        for (const [, count] of variable.histogram) {
          const column = document.createElement("div");
          column.style.height = `${(100 * count) / top}%`;
          hist.appendChild(column);
        }
        div.appendChild(hist);
      }
    }
    box.appendChild(div);
  }
}

function bar(label, p) {
  const row = document.createElement("div");
  row.className = "bar";
  row.innerHTML = `<span class="fill"></span><span class="p"></span><span class="value"></span>`;
  row.querySelector(".fill").style.width = `${Math.round(p * 120)}px`;
  row.querySelector(".p").textContent = p.toFixed(3);
  row.querySelector(".value").textContent = label;
  row.title = label;
  return row;
}

function drawCategories(categories) {
  const body = $("categories").querySelector("tbody");
  body.textContent = "";
  for (const c of categories) {
    const tr = document.createElement("tr");
    tr.dataset.label = c.label;
    for (const cell of [c.label, c.instances]) {
      const td = document.createElement("td");
      td.textContent = cell;
      tr.appendChild(td);
    }
    const reliability = document.createElement("td");
    reliability.appendChild(bar(c.instances > 1 ? "" : "(needs 2)", c.accuracy));
    tr.appendChild(reliability);
    const margin = document.createElement("td");
    margin.textContent = c.margin.toFixed(2);
    tr.appendChild(margin);
    body.appendChild(tr);
  }
}

const PALETTE = ["#d32f2f", "#1976d2", "#388e3c", "#f57c00", "#7b1fa2", "#00838f", "#5d4037"];
function drawRelations(examples) {
  const svg = $("relations");
  svg.textContent = "";
  // target minus landmark: x across (right positive), z away from the camera (up in the plot)
  const scale = 100 / Math.max(0.3, ...examples.map((e) => Math.max(Math.abs(e.offset[0]), Math.abs(e.offset[2]))));
  svg.appendChild(el("line", { x1: -105, y1: 0, x2: 105, y2: 0, stroke: "#bbb" }));
  svg.appendChild(el("line", { x1: 0, y1: -105, x2: 0, y2: 105, stroke: "#bbb" }));
  svg.appendChild(el("circle", { cx: 0, cy: 0, r: 4, fill: "#000" }, "landmark"));
  const descriptions = [...new Set(examples.map((e) => e.description))];
  for (const e of examples) {
    const colour = PALETTE[descriptions.indexOf(e.description) % PALETTE.length];
    svg.appendChild(el("circle", { class: "example", cx: e.offset[0] * scale, cy: -e.offset[2] * scale, r: 4, fill: colour }, e.description));
  }
  descriptions.forEach((d, i) => {
    const y = 112 + Math.floor(i / 2) * 11; // two columns of legend under the plot
    const x = -105 + (i % 2) * 110;
    svg.appendChild(el("circle", { cx: x + 4, cy: y - 3, r: 3.5, fill: PALETTE[i % PALETTE.length] }));
    svg.appendChild(el("text", { x: x + 11, y }, null, d));
  });
  if (!examples.length) svg.appendChild(el("text", { x: -60, y: -50 }, null, "no relations taught yet"));
  svg.appendChild(el("text", { x: 60, y: -3 }, null, "right →"));
  svg.appendChild(el("text", { x: 3, y: -98 }, null, "↑ behind"));
}

function el(name, attributes, title, text) {
  const node = document.createElementNS(SVG, name);
  for (const [key, value] of Object.entries(attributes)) node.setAttribute(key, value);
  if (title) { const t = document.createElementNS(SVG, "title"); t.textContent = title; node.appendChild(t); }
  if (text) node.textContent = text;
  return node;
}

// ---------------------------------------------------------------- camera overlay
function drawOverlay(message) {
  overlay = message;
  redrawOverlay();
}

function redrawOverlay() {
  const svg = $("overlay");
  svg.textContent = "";
  if (overlay) {
    svg.setAttribute("viewBox", `0 0 ${overlay.size[0]} ${overlay.size[1]}`);
    for (const s of overlay.segments) { // labels first: the outlines stay visible over them
      const label = s.label ? `: ${s.label} ${s.score.toFixed(2)}` : s.kind === "focus" ? " (in focus)" : "";
      tag(svg, s.box[0], s.box[1] + s.box[3] + 14, `${s.name}${label}`);
    }
    for (const s of overlay.segments) {
      const cls = `segment ${s.kind}${s.name === selected ? " selected" : ""}`;
      const shape = el("polygon", { class: cls, points: s.polygon.map((p) => p.join(",")).join(" "), "data-name": s.name });
      shape.addEventListener("click", () => choose(s.name));
      shape.style.pointerEvents = "all";
      svg.appendChild(shape);
    }
  }
  if (grounding) {
    for (const search of grounding.searches) {
      for (const c of search.candidates) {
        const cls = grounding.final ? "referent" : "candidate";
        svg.appendChild(el("polygon", { class: cls, points: c.polygon.map((p) => p.join(",")).join(" "), "data-name": c.name, "data-entity": search.entity }));
      }
    }
  }
}

function tag(svg, x, y, text) {
  const group = el("g", { class: "tag" });
  const label = el("text", { x: x + 2, y }, null, text);
  group.appendChild(el("rect", { x, y: y - 11, width: 6.5 * text.length + 4, height: 14 }));
  group.appendChild(label);
  svg.appendChild(group);
}

// ---------------------------------------------------------------- grounding
function drawGrounding(message) {
  grounding = message;
  const box = $("grounding");
  box.textContent = "";
  const words = document.createElement("div");
  words.className = "words";
  words.textContent = message.words.join(" ") + (message.final ? `  → ${message.outcome}` : " …");
  box.appendChild(words);
  for (const search of message.searches) {
    const div = document.createElement("div");
    div.className = `search${message.final ? " final" : ""}`;
    div.dataset.entity = search.entity;
    const img = document.createElement("img");
    img.src = search.saliency;
    img.alt = `saliency of ${search.entity}`;
    const text = document.createElement("div");
    const names = search.candidates.map((c) => `${c.name} (${c.score.toFixed(2)})`).join(", ") || "none";
    text.innerHTML = `<b></b><div class="looks"></div><div class="found"></div>`;
    text.querySelector("b").textContent = search.entity;
    text.querySelector(".looks").textContent = `looks for: ${[...search.words, search.noun || "…"].join(" ")}`;
    const peak = search.saliency_max == null ? "no saliency: every object alike" : `red = ${search.saliency_max.toFixed(2)}`;
    text.insertAdjacentHTML("beforeend", `<div class="peak"></div>`);
    text.querySelector(".peak").textContent = `saliency: ${peak}`;
    text.querySelector(".found").textContent = `${message.final ? "referents" : "candidates"}: ${names}`;
    div.append(img, text);
    if (search.noun_colours) { // a taught noun: the colours of its instances, with a legend
      const colours = document.createElement("figure");
      colours.className = "noun-colours";
      const map = document.createElement("img");
      map.src = search.noun_colours;
      map.alt = `colours of a taught ${search.noun}`;
      const caption = document.createElement("figcaption");
      caption.innerHTML = `<span class="ramp jet"></span> <span class="meaning"></span>`;
      caption.querySelector(".meaning").textContent =
        `colours of what you taught as “${search.noun}”: blue rare … red its commonest (${search.noun_colours_max.toFixed(2)}); dark: never seen on one`;
      colours.append(map, caption);
      div.appendChild(colours);
    }
    box.appendChild(div);
  }
  if (!message.searches.length) box.insertAdjacentHTML("beforeend", `<p class="empty">nothing to look for</p>`);
  redrawOverlay();
}

// ---------------------------------------------------------------- scene
function drawScene(scene) {
  $("scene-controls").style.display = scene.controllable ? "" : "none";
  const select = $("scene-object");
  const keep = select.value;
  select.textContent = "";
  for (const o of scene.objects) {
    const option = document.createElement("option");
    option.value = o.id;
    option.textContent = `${o.id}${o.id === scene.focus ? " (in focus)" : o.position ? "" : " (off the table)"}`;
    select.appendChild(option);
  }
  if (keep) select.value = keep;
}

function choose(name) {
  selected = name;
  if ([...$("scene-object").options].some((o) => o.value === name)) $("scene-object").value = name;
  redrawOverlay();
}

function scene(kind, value) { send({ type: "scene", kind, value }); }

document.querySelectorAll("[data-scene]").forEach((button) =>
  button.addEventListener("click", () => {
    const id = $("scene-object").value;
    const kind = button.dataset.scene;
    if (kind === "hide") scene("show", "none");
    else scene(kind, id);
  }));
document.querySelectorAll("[data-move]").forEach((button) =>
  button.addEventListener("click", () => {
    const [dx, dy] = button.dataset.move.split(",").map(Number);
    scene("move", { id: $("scene-object").value, by: [dx, dy, 0] });
  }));
document.querySelectorAll("[data-rotate]").forEach((button) =>
  button.addEventListener("click", () => scene("rotate", { id: $("scene-object").value, degrees: Number(button.dataset.rotate) })));
$("scene-object").addEventListener("change", (e) => choose(e.target.value));
$("place-form").addEventListener("submit", (e) => {
  e.preventDefault();
  scene("place", { id: $("scene-object").value, x: Number($("place-x").value), y: Number($("place-y").value) });
});

// ---------------------------------------------------------------- typing and commands
function say(text) { if (text.trim()) send({ type: "say", text }); }
$("say-form").addEventListener("submit", (e) => {
  e.preventDefault();
  say($("utterance").value);
  $("utterance").value = "";
  typed = "";
});
let typed = ""; // the words finished so far, as last sent (the agent hears them as they come)
$("utterance").addEventListener("input", () => {
  const text = $("utterance").value;
  const complete = text.replace(/\S+$/, "").trim(); // the words finished so far
  const open = socket && socket.readyState === WebSocket.OPEN;
  if (complete !== typed && open) { typed = complete; socket.send(JSON.stringify({ type: "typing", text: complete })); }
});
document.querySelectorAll("[data-say]").forEach((b) => b.addEventListener("click", () => say(b.dataset.say)));
$("correct-form").addEventListener("submit", (e) => {
  e.preventDefault();
  const noun = $("correction").value.trim();
  if (noun) say(`No, this is a ${noun}.`);
});
$("backend-form").addEventListener("submit", (e) => { e.preventDefault(); send({ type: "backend", spec: $("backend").value }); });
$("save-form").addEventListener("submit", (e) => { e.preventDefault(); send({ type: "save", directory: $("save-dir").value || null }); });

connect();
