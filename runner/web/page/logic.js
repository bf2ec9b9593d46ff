// The page's pure parts, without the DOM, unit-tested with Node's test runner
// (tests/web/page_logic_test.mjs): the lockstep frame arithmetic, retry and backoff, the
// pair's size in visual angle, where an XAB trial's three clips go, which steps of the
// session are the trial loop's and which step follows a pause, the prompts a trial asks in
// turn and the body its answers are posted in (tests/web/trial_questions_test.mjs). The steps and their texts
// are the server's (the session core's), and so is the number of refreshes a movie frame
// is held for (the reply to POST /api/session): the page adds none. The clip layout and the dropped-refresh rule are the lab
// window's too; both languages pass one table of cases each, in tests/cases/.

// One display refresh of a playing pair. `c` is the clock of the trial so far
// ({ onset: null } at the start); `ts` the refresh's rAF timestamp (ms), `periodMs` the
// measured refresh period, `hold` refreshes per movie frame, `n` frames of the shorter
// clip. Refreshes are counted from the timestamps, so a late callback skips ahead (and
// counts the refreshes it dropped) instead of slowing the movie. Returns the new clock
// with m (movie frames since the first) and k = m mod n (the frame both halves show).
export function advance(c, ts, periodMs, hold, n) {
  const out = { ...c };
  if (out.onset === null || out.onset === undefined) {
    Object.assign(out, { onset: ts, tick: 0, dropped: 0, maxGap: 0 });
  } else {
    const gap = ts - out.last;
    out.dropped += droppedRefreshes(gap, periodMs);
    out.tick += Math.max(1, Math.round(gap / periodMs));
    out.maxGap = Math.max(out.maxGap, gap);
  }
  out.last = ts;
  out.m = Math.floor(out.tick / hold);
  out.k = out.m % n;
  return out;
}

// Refreshes dropped over one interval of `gap` between two refreshes' timestamps, the
// refresh period being `period` (one unit for both; ms here): an interval over 1.5 periods
// drops round(gap / period) - 1, else none. The lab window's DroppedByInterval
// (runner/present/swap_clock.h); tests/cases/dropped_refresh_cases.json pins both.
export function droppedRefreshes(gap, period) {
  return gap > 1.5 * period ? Math.round(gap / period) - 1 : 0;
}

// Whether an HTTP status ends the retries: another 4xx than 408 and 429 is final.
export function isFinal(status) {
  return status >= 400 && status < 500 && status !== 429 && status !== 408;
}

// The wait (ms) before retry `attempt` (0-based): 250 ms, doubling, at most 8 s.
export function backoffMs(attempt) {
  return Math.min(8000, 250 * 2 ** Math.min(attempt, 16));
}

// The pair's width in degrees when the calibration gives its size on screen, else 0.
export function shownDegrees(proto, calib) {
  return proto.pair_width_deg > 0 && calib.pxPerMm && calib.distanceCm ? proto.pair_width_deg : 0;
}

// The canvas's size in CSS pixels for two clips of clipW x clipH side by side: `deg`
// degrees of visual angle at the calibrated distance, else fitted to 96 % of the window's
// width and 90 % of its height.
export function pairSizePx(clipW, clipH, proto, calib, windowW, windowH) {
  const aspect = (2 * clipW) / clipH;
  let width = Math.min(windowW * 0.96, windowH * 0.9 * aspect);
  const deg = shownDegrees(proto, calib);
  if (deg > 0) width = 2 * calib.distanceCm * 10 * Math.tan((deg * Math.PI) / 360) * calib.pxPerMm;
  return { width, height: width / aspect };
}

// Where a trial's parts go on its canvas (canvas pixels, from the top-left), by the lab
// window's rules (runner/present/pair_layout.h, ArrangeClips): a pair side by side; an
// XAB trial's reference (design.kind "xab") centred above its two candidates
// ("reference_above", a gap of h/16 between the rows) or between them in one row
// ("reference_between", gaps of h/16), with a band for its label right above it; a band
// for design.question, when there is one, above everything. A band is h/8 high. Every
// clip is w x h. Returns { width, height, left, right, reference, question, label }, each
// part { x, y, w, h } or null. tests/cases/trial_layout_cases.json pins both.
export function trialLayout(design, w, h) {
  if (isRatingDesign(design))  // one clip at a time, the question asked after it
    return { width: w, height: h, left: { x: 0, y: 0, w, h }, right: null, reference: null, question: null, label: null };
  const xab = !!design && design.kind === 'xab';
  const between = xab && design.layout === 'reference_between';
  const band = Math.max(1, Math.round(h / 8)), gap = Math.max(1, Math.round(h / 16));
  const rect = (x, y) => ({ x, y, w, h });
  const out = { width: between ? 3 * w + 2 * gap : 2 * w, reference: null, question: null, label: null };
  let y = 0;
  if (design && design.question) { out.question = { x: 0, y: 0, w: out.width, h: band }; y = band; }
  if (!xab) {
    out.left = rect(0, y); out.right = rect(w, y);
  } else if (between) {
    out.label = { x: w + gap, y, w, h: band };
    y += band;
    out.left = rect(0, y); out.reference = rect(w + gap, y); out.right = rect(2 * w + 2 * gap, y);
  } else {
    out.label = { x: Math.floor(w / 2), y, w, h: band };
    y += band;
    out.reference = rect(Math.floor(w / 2), y);
    y += h + gap;
    out.left = rect(0, y); out.right = rect(w, y);
  }
  out.height = y + h;
  return out;
}

// The canvas's size in CSS pixels for a trial laid out as `layout` (trialLayout) with
// clips clipW wide: its two candidates `deg` degrees wide at the calibrated distance, as
// for a pair, else fitted to 96 % of the window's width and 90 % of its height. For a
// pair without a question this is pairSizePx.
export function trialSizePx(layout, clipW, proto, calib, windowW, windowH) {
  if (!layout.reference && !layout.question && layout.right)
    return pairSizePx(clipW, layout.height, proto, calib, windowW, windowH);
  let scale = Math.min((windowW * 0.96) / layout.width, (windowH * 0.9) / layout.height);
  const deg = shownDegrees(proto, calib);
  if (deg > 0) scale = (2 * calib.distanceCm * 10 * Math.tan((deg * Math.PI) / 360) * calib.pxPerMm) / (2 * clipW);
  return { width: layout.width * scale, height: layout.height * scale };
}

// Whether a step is one of the trial loop's (a trial, or the break before one).
export function inTrials(step) {
  return step.kind === 'trial' || step.kind === 'break';
}

// The step after the pause of trial step `trial` (the server's step, whose `pause` names
// its `stop`) once DOM key `key` is pressed on the pause's screen: Escape again is the
// stop the server named, another key the same trial, shown again.
export function afterPause(trial, key) {
  return key === 'Escape' ? trial.pause.stop : trial;
}

// The DOM key value of a protocol's key name (LEFT, RIGHT, A, ...).
const KEY_NAMES = { LEFT: 'ArrowLeft', RIGHT: 'ArrowRight', UP: 'ArrowUp', DOWN: 'ArrowDown',
                    SPACE: ' ', ENTER: 'Enter' };
export function domKey(name) {
  return KEY_NAMES[name] || name.toUpperCase();
}

// What the questionnaire's form holds for item `q` (the server's: id, prompt, type,
// choices [{value, text}], minimum, maximum, unit, range), the `i`-th: its legend (the
// prompt; a number's with its range and unit, "Age (18 to 99 years)"), and either one
// input (a number's with min and max, a text's of at most 64 characters) or, for a choice
// or a scale, a radio button per answer labelled with its text (a scale's point with its
// label). Element ids: q<i> for an input, q<i>_<j> for answer j.
export function questionnaireFields(q, i) {
  const legend = q.type === 'number' && q.range ? `${q.prompt} (${q.range})` : q.prompt;
  if (q.type === 'number') {
    return { legend, input: { type: 'number', name: q.id, required: true, id: 'q' + i, step: 'any',
                              min: q.minimum ?? 0, max: q.maximum ?? 1000000 } };
  }
  if (q.type === 'text') {
    return { legend, input: { type: 'text', name: q.id, required: true, id: 'q' + i,
                              maxLength: 64, autocomplete: 'off' } };
  }
  const choices = q.choices || (q.options || []).map((o) => ({ value: o, text: o }));
  return { legend, radios: choices.map((c, j) => ({ type: 'radio', name: q.id, value: c.value,
                                                    required: true, id: `q${i}_${j}`, text: c.text })) };
}

// The prompts of a trial's questions in the order they are asked (the server's
// design.questions [{id, prompt}]; a design sent without them asks one, design.question).
// The first is shown with the clips' first frame, each next one, in its place above the
// clips, once the one before is answered; the clips play on throughout. '' : no prompt.
export function trialPrompts(design) {
  const d = design || {};
  const qs = Array.isArray(d.questions) && d.questions.length ? d.questions : [{ prompt: d.question }];
  return qs.map((q) => q.prompt || '');
}

// One question's answer: `response` ('left' | 'right') by a key at `keyMs`, the question
// shown since `onsetMs` (the timestamp of the refresh that first showed it: the clips'
// first frame for the first question), both ms on performance.now()'s clock. rt_s: s,
// never negative.
export function questionAnswer(response, keyMs, onsetMs) {
  return { response, rt_s: Math.max(0, (keyMs - onsetMs) / 1000) };
}

// The body POSTed for an answered trial: `fields` (session, trial, expression, a_left and
// the trial's timing) with the first question's answer as response and rt_s and, when the
// trial asked several, `further`: the others' [{response, rt_s}] in their order. `answers`
// holds one questionAnswer per question asked (at least one).
export function trialBody(fields, answers) {
  if (!answers.length) throw new Error('a trial body needs the first question\'s answer');
  const body = { ...fields, response: answers[0].response, rt_s: answers[0].rt_s };
  if (answers.length > 1) body.further = answers.slice(1).map(({ response, rt_s }) => ({ response, rt_s }));
  return body;
}

// The clip of a trial laid out as `layout` (trialLayout) under a point (x, y) of the
// canvas's own pixels: 'left' or 'right' for the two candidates (a click or a tap on one
// chooses it), null for the reference, the question band or the space between.
export function clipAt(layout, x, y) {
  for (const side of ['left', 'right']) {
    const r = layout[side];
    if (r && x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h) return side;
  }
  return null;
}

// A point of a pointer event at (clientX, clientY) in the pixels of a canvas `width` x
// `height` shown in the CSS box `rect` ({left, top, width, height}).
export function canvasPoint(clientX, clientY, rect, width, height) {
  return { x: ((clientX - rect.left) * width) / rect.width, y: ((clientY - rect.top) * height) / rect.height };
}

// "Trial 3 of 24 · about 4 minutes left" for planned trial `index` (1-based) of `plan`
// (repeats included, as the server plans them), the time left estimated from the median
// of `trialMs` (the trials so far, each from its loading to its answer's acknowledgement);
// without any yet, the count alone.
export function progressText(index, plan, trialMs) {
  const total = plan.length, left = Math.max(0, total - index + 1);
  let text = `Trial ${index} of ${total}`;
  if (trialMs.length) {
    const sorted = [...trialMs].sort((a, b) => a - b);
    const minutes = (left * sorted[Math.floor(sorted.length / 2)]) / 60000;
    text += minutes < 1 ? ' · less than a minute left'
                        : ` · about ${Math.ceil(minutes)} minute${Math.ceil(minutes) === 1 ? '' : 's'} left`;
  }
  return text;
}

// Whether a browser is a phone's or a tablet's: navigator.userAgentData.mobile where the
// browser has it, else its user agent (iPad OS reports a Mac with a touch screen).
export function isMobile(userAgent, userAgentData, maxTouchPoints) {
  if (userAgentData && typeof userAgentData.mobile === 'boolean' && userAgentData.mobile) return true;
  if (/Mobi|Android|iPhone|iPad|iPod/.test(userAgent)) return true;
  return /Macintosh/.test(userAgent) && maxTouchPoints > 1;
}

// Whether a design rates clips (ITU-T P.910's ACR and DCR, one at a time; MUSHRA's together).
export function isRatingDesign(design) {
  return !!design && (design.kind === 'acr' || design.kind === 'dcr' || design.kind === 'mushra');
}

// What the rating screen offers for a question's scale (the server's {kind, lowest,
// points, labels, min, max}): a categorical scale's points, the highest first as P.910
// lays them out, each {value, label, key} (key: the digit that picks it, for up to 9
// points, 0 for a tenth); a slider's {min, max, low, high} (its ends' labels).
export function ratingChoices(scale) {
  if (scale.kind === 'slider') return { slider: { min: scale.min, max: scale.max, low: scale.labels[0], high: scale.labels[1] } };
  const points = [];
  for (let i = scale.points - 1; i >= 0; --i) {
    const value = scale.lowest + i;
    points.push({ value, label: scale.labels[i], key: scale.points <= 10 ? String((i + 1) % 10) : null });
  }
  return { points };
}

// The body of an answered rating trial: `fields` (session, trial, expression, a_left and
// the timing), the ratings [{value, first_move_s, submit_s}] in question order, plays and
// the share of the clip watched.
export function ratingBody(fields, ratings, plays, watched) {
  if (!ratings.length) throw new Error('a rating trial needs a rating per question');
  return { ...fields, ratings, plays, watched: Math.max(0, Math.min(1, watched)) };
}

// A MUSHRA trial's hidden clips' labels: A, B, ... in the order shown.
export function mushraLabel(i) {
  return String.fromCharCode(65 + i);
}

// Where a MUSHRA trial's `count` tiles of w x h go on its canvas (the reference first):
// up to 4 a row, each under a label band of h/10 (at least 24 px), 2 % of w apart.
// Returns { width, height, band, tiles: [{x, y, w, h}] } in canvas pixels.
export function mushraGrid(count, w, h) {
  const cols = Math.min(4, count), rows = Math.ceil(count / cols);
  const band = Math.max(24, Math.round(h / 10)), gap = Math.max(4, Math.round(w / 50));
  const tiles = [];
  for (let i = 0; i < count; ++i) {
    const col = i % cols, row = Math.floor(i / cols);
    tiles.push({ x: gap + col * (w + gap), y: band + row * (h + band), w, h });
  }
  return { width: gap + cols * (w + gap), height: rows * (h + band) + gap, band, tiles };
}

// Whether a MUSHRA trial may be submitted: every slider (values[question][clip]) moved and,
// unless the design lets a clip be rated unplayed (playThrough false), every clip played
// through (watched[clip], its share of one loop shown, at least 0.98).
export function mushraReady(values, watched, playThrough = true) {
  return values.every((q) => q.every((v) => v !== null)) && (!playThrough || watched.every((x) => x >= 0.98));
}
