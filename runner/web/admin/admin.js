// The experimenter's dashboard: /admin/api/state once a second, drawn as tables. Every
// value is set as text (textContent), never as markup: participants' browsers supply
// some of these strings.
"use strict";

const STATES = ["joined", "in progress", "finished", "abandoned", "screened out", "excluded"];

function cell(row, text, numeric) {
  const td = document.createElement("td");
  td.textContent = text;
  if (numeric) td.className = "num";
  row.appendChild(td);
}

function fill(tableId, rows) {
  const body = document.querySelector("#" + tableId + " tbody");
  body.replaceChildren(...rows);
}

function ago(seconds) {
  if (seconds < 0) return "before this server started";
  if (seconds < 90) return Math.round(seconds) + " s ago";
  if (seconds < 5400) return Math.round(seconds / 60) + " min ago";
  return (seconds / 3600).toFixed(1) + " h ago";
}

function participantRow(p) {
  const tr = document.createElement("tr");
  tr.className = p.state.replace(" ", "-");
  tr.dataset.participant = p.participant;
  cell(tr, p.participant);
  cell(tr, p.state);
  cell(tr, p.cell > 0 ? String(p.cell) : "", true);
  cell(tr, p.trials_answered + " of " + p.trials_planned, true);
  cell(tr, p.catch_answered > 0 ? p.catch_right + " of " + p.catch_answered : "", true);
  cell(tr, p.browser);
  cell(tr, p.refresh_hz > 0 ? p.refresh_hz.toFixed(0) + " Hz" : "", true);
  cell(tr, p.trials_answered > 0 ? (100 * p.dropped_share).toFixed(1) + " %" : "", true);
  cell(tr, p.device);
  cell(tr, p.consented ? "given" : "");
  cell(tr, ago(p.last_seen_s));
  cell(tr, p.excluded_by.join(", "));
  return tr;
}

function draw(s) {
  document.getElementById("study").textContent = s.study;
  document.title = "facestudy: " + s.study;
  document.getElementById("updated").textContent =
    "updated " + s.now + "; a participant silent for " + s.abandon_after_minutes +
    " min has abandoned";
  document.getElementById("updated").classList.remove("stale");
  const counts = STATES.map((k) => {
    const li = document.createElement("li");
    const b = document.createElement("b");
    b.textContent = String(s.counts[k]);
    li.append(b, k);
    return li;
  });
  document.getElementById("counts").replaceChildren(...counts);
  document.getElementById("cells-section").hidden = s.cells.length === 0;
  fill("cells", s.cells.map((c) => {
    const tr = document.createElement("tr");
    cell(tr, String(c.cell), true);
    cell(tr, String(c.finished), true);
    cell(tr, String(c.in_progress), true);
    cell(tr, String(c.abandoned), true);
    cell(tr, c.quota > 0 ? String(c.quota) : "none", true);
    return tr;
  }));
  const results = s.results || [];
  document.getElementById("results-section").hidden = !s.show_results;
  fill("results", results.map((r) => {
    const tr = document.createElement("tr");
    cell(tr, r.condition_a);
    cell(tr, r.condition_b);
    cell(tr, String(r.trials), true);
    cell(tr, r.trials > 0 ? (100 * r.chose_a / r.trials).toFixed(0) + " %" : "", true);
    return tr;
  }));
  fill("participants", s.participants.map(participantRow));
  document.getElementById("notes").replaceChildren(...s.notes.map((n) => {
    const li = document.createElement("li");
    li.textContent = n;
    return li;
  }));
}

async function poll() {
  try {
    const r = await fetch("/admin/api/state", { cache: "no-store" });
    if (!r.ok) throw new Error(r.status + " " + (await r.text()).trim());
    draw(await r.json());
  } catch (e) {
    const u = document.getElementById("updated");
    u.textContent = "not updated: " + e.message;
    u.classList.add("stale");
  }
  setTimeout(poll, 1000);
}

poll();
