// The page's pure parts under Node's own test runner (node --test): the lockstep frame
// arithmetic, retry and backoff, the pair's visual angle, where an XAB trial's three clips
// go, the trial loop's steps and the step after a pause. The clip layout and the dropped-refresh rule are checked
// against the tables of cases in tests/cases/, which the lab window's C++ tests read too
// (tests/runner/present/pair_layout_test.cpp, swap_clock_test.cpp).
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import test from 'node:test';

import { advance, afterPause, backoffMs, domKey, droppedRefreshes, inTrials, isFinal, pairSizePx,
  shownDegrees, trialLayout, trialSizePx } from '../../runner/web/page/logic.js';

const cases = (name) => JSON.parse(readFileSync(new URL('../cases/' + name, import.meta.url), 'utf8')).cases;

const period = 1000 / 60;

function run(timestamps, hold, n) {
  let c = { onset: null };
  const ks = [];
  for (const ts of timestamps) { c = advance(c, ts, period, hold, n); ks.push(c.k); }
  return { c, ks };
}

test('on time, each movie frame is held for `hold` refreshes and wraps exactly', () => {
  const ts = Array.from({ length: 13 }, (_, i) => 1000 + i * period);
  const { c, ks } = run(ts, 2, 3);
  assert.deepEqual(ks, [0, 0, 1, 1, 2, 2, 0, 0, 1, 1, 2, 2, 0]);
  assert.equal(c.dropped, 0);
  assert.equal(c.tick, 12);
  assert.equal(c.onset, 1000);
});

test('a late refresh skips ahead and counts the refreshes it dropped', () => {
  // Refreshes 0, 1, then 4 (two lost), then 5.
  const { c, ks } = run([0, period, 4 * period, 5 * period], 1, 100);
  assert.deepEqual(ks, [0, 1, 4, 5]);
  assert.equal(c.dropped, 2);
  assert.ok(Math.abs(c.maxGap - 3 * period) < 1e-9);
});

test('jitter under half a period neither drops nor skips', () => {
  const { c, ks } = run([0, period * 1.3, period * 1.9, period * 3.2], 1, 100);
  assert.deepEqual(ks, [0, 1, 2, 3]);
  assert.equal(c.dropped, 0);
});

test('retries: 5xx, 408 and 429 are retried, other 4xx are final; backoff doubles to 8 s', () => {
  for (const s of [400, 401, 403, 404, 409, 413]) assert.equal(isFinal(s), true, String(s));
  for (const s of [408, 429, 500, 502, 503]) assert.equal(isFinal(s), false, String(s));
  assert.deepEqual([0, 1, 2, 3, 4, 5, 6].map(backoffMs), [250, 500, 1000, 2000, 4000, 8000, 8000]);
  assert.equal(backoffMs(1000), 8000);
});

test('the pair spans its visual angle at the calibrated distance, else fits the window', () => {
  const proto = { pair_width_deg: 20 };
  const calib = { pxPerMm: 4, distanceCm: 57 };
  assert.equal(shownDegrees(proto, calib), 20);
  const s = pairSizePx(512, 512, proto, calib, 1920, 1080);
  // 2 * 570 mm * tan(10 deg) * 4 px/mm
  assert.ok(Math.abs(s.width - 2 * 570 * Math.tan(Math.PI / 18) * 4) < 1e-9);
  assert.ok(Math.abs(s.height - s.width / 2) < 1e-9);
  assert.equal(shownDegrees(proto, { pxPerMm: 4 }), 0);  // no distance: fitted
  const fit = pairSizePx(512, 512, proto, {}, 1000, 1000);
  assert.equal(fit.width, 960);
  const tall = pairSizePx(512, 512, { pair_width_deg: 0 }, {}, 4000, 1000);
  assert.equal(tall.width, 1800);  // 90 % of the height times the aspect of 2
});

test('steps: a trial and a break are the trial loop\'s; the protocol\'s key names', () => {
  assert.equal(inTrials({ kind: 'trial' }), true);
  assert.equal(inTrials({ kind: 'break' }), true);
  for (const k of ['instructions', 'end', 'questionnaire', 'done']) assert.equal(inTrials({ kind: k }), false);
  assert.equal(domKey('LEFT'), 'ArrowLeft');
  assert.equal(domKey('f'), 'F');
});

test('a pause goes to the stop the server names at Escape, else back to its trial', () => {
  // A trial step as the server sends it (tests/runner/web/web_study_test.cpp checks its form).
  const stopped = { kind: 'stopped', text: 'Stopped. Open this link again to continue where you left off.', trial: 0 };
  const trial = { kind: 'trial', text: '', trial: 7,
                  pause: { kind: 'pause', text: 'Paused.', trial: 7, stop: stopped } };
  assert.equal(afterPause(trial, 'Escape'), stopped);
  assert.equal(inTrials(afterPause(trial, 'Escape')), false);
  for (const k of [' ', 'ArrowLeft', 'F', 'Enter']) assert.equal(afterPause(trial, k), trial, k);
});

test('the page computes no hold: logic.js and app.js leave refreshes per movie frame to the server', () => {
  // The rule is session::RefreshesPerMovieFrame (runner/session/), answered by POST /api/session.
  for (const f of ['logic.js', 'app.js']) {
    const src = readFileSync(new URL('../../runner/web/page/' + f, import.meta.url), 'utf8');
    assert.equal(/movie_fps/.test(src), false, f);
    assert.equal(/Math\.round\([^)]*hz/.test(src), false, f);
  }
  const app = readFileSync(new URL('../../runner/web/page/app.js', import.meta.url), 'utf8');
  assert.match(app, /\.refreshes_per_movie_frame\b/);
  assert.equal(/Paused\.|Stopped\./.test(app), false);  // the pause's words are the server's
});

test('three clips in lockstep: every clip shows the same k on every refresh, late ones included', () => {
  // advance() gives one k per refresh and the player draws it into every clip; the frames
  // each clip would show are the same sequence, with drops skipping ahead in all three.
  const ts = [0, period, 2 * period, 5 * period, 6 * period, 9 * period];
  const { ks } = run(ts, 2, 4);
  const clips = [ks, ks.slice(), ks.slice()];
  assert.deepEqual(ks, [0, 0, 1, 2, 3, 0]);
  for (const c of clips) assert.deepEqual(c, ks);
});

test('every trial is laid out as the lab window lays it out (tests/cases/trial_layout_cases.json)', () => {
  const all = cases('trial_layout_cases.json');
  assert.ok(all.length >= 10);
  for (const c of all) {
    const l = trialLayout(c.design, c.w, c.h);
    const got = { width: l.width, height: l.height };
    for (const k of ['left', 'right', 'reference', 'question', 'label']) got[k] = l[k];
    assert.deepEqual(got, c.expect, c.what);
  }
});

test('refreshes are dropped as the lab window drops them (tests/cases/dropped_refresh_cases.json)', () => {
  const all = cases('dropped_refresh_cases.json');
  assert.ok(all.length >= 10);
  for (const c of all) assert.equal(droppedRefreshes(c.interval, c.period), c.dropped, c.what);
  // advance() counts them so: one late refresh of each case after an on-time first.
  for (const c of all) {
    const first = advance({ onset: null }, 0, c.period, 1, 1000);
    assert.equal(advance(first, c.interval, c.period, 1, 1000).dropped, c.dropped, c.what);
  }
});

test('a pair without a question is sized as before', () => {
  const l = trialLayout({ kind: 'pairs', layout: 'reference_above', question: '' }, 480, 640);
  const proto = { pair_width_deg: 0 };
  assert.deepEqual(trialSizePx(l, 480, proto, {}, 1280, 1024), pairSizePx(480, 640, proto, {}, 1280, 1024));
  assert.deepEqual(trialLayout(undefined, 480, 640).right, l.right);  // no design sent
});

test('an XAB canvas keeps its candidates at the pair\'s visual angle, or fits the window', () => {
  const calib = { pxPerMm: 4, distanceCm: 57 };
  const proto = { pair_width_deg: 10 };
  const l = trialLayout({ kind: 'xab', layout: 'reference_between', question: 'q' }, 160, 120);
  const s = trialSizePx(l, 160, proto, calib, 4000, 4000);
  const pair = pairSizePx(160, 120, proto, calib, 4000, 4000);
  assert.ok(Math.abs((s.width * 320) / l.width - pair.width) < 1e-9);  // two candidates
  const fit = trialSizePx(l, 160, { pair_width_deg: 0 }, {}, 1000, 800);
  assert.ok(fit.width <= 960 + 1e-9 && fit.height <= 720 + 1e-9);
  assert.ok(Math.abs(fit.width / fit.height - l.width / l.height) < 1e-9);
});
