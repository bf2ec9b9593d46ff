// The page's pure parts under Node's own test runner (node --test): the lockstep frame
// arithmetic, retry and backoff, the pair's visual angle, and the steps' texts.
import assert from 'node:assert/strict';
import test from 'node:test';

import { advance, backoffMs, domKey, inTrials, isFinal, pairSizePx, shownDegrees, stepText }
  from '../../runner/web/page/logic.js';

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

test('steps: the server\'s texts are shown, a break has a fallback, the trial loop\'s kinds', () => {
  assert.equal(stepText({ kind: 'instructions', text: 'Hello' }), 'Hello');
  assert.equal(stepText({ kind: 'break', text: '' }), 'Break. Press any key.');
  assert.equal(stepText({ kind: 'end', text: 'Done.' }), 'Done.');
  assert.equal(inTrials({ kind: 'trial' }), true);
  assert.equal(inTrials({ kind: 'break' }), true);
  for (const k of ['instructions', 'end', 'questionnaire', 'done']) assert.equal(inTrials({ kind: k }), false);
  assert.equal(domKey('LEFT'), 'ArrowLeft');
  assert.equal(domKey('f'), 'F');
});
