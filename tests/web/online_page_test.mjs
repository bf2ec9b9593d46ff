// The page's pieces for an online study (logic.js): which clip a click or a tap chooses,
// the point of a pointer event on a scaled canvas, "trial N of M" with the time left, and
// what counts as a phone or a tablet.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { canvasPoint, clipAt, isMobile, progressText, trialLayout } from '../../runner/web/page/logic.js';

test('a click chooses the candidate under it, never the reference or the band', () => {
  const pair = trialLayout({ kind: 'pairs' }, 320, 240);
  assert.equal(clipAt(pair, 10, 10), 'left');
  assert.equal(clipAt(pair, 319, 239), 'left');
  assert.equal(clipAt(pair, 320, 0), 'right');
  assert.equal(clipAt(pair, 640, 100), null);  // past the canvas
  const xab = trialLayout({ kind: 'xab', layout: 'reference_between', question: 'Which?' }, 320, 240);
  assert.equal(clipAt(xab, xab.reference.x + 5, xab.reference.y + 5), null);
  assert.equal(clipAt(xab, 5, 5), null);  // the question band
  assert.equal(clipAt(xab, xab.right.x + 1, xab.right.y + 1), 'right');
  const above = trialLayout({ kind: 'xab', layout: 'reference_above' }, 320, 240);
  assert.equal(clipAt(above, above.left.x + 5, above.left.y + 5), 'left');
});

test('a pointer on a canvas shown at half its size lands on its own pixels', () => {
  const rect = { left: 100, top: 50, width: 320, height: 120 };
  assert.deepEqual(canvasPoint(260, 110, rect, 640, 240), { x: 320, y: 120 });
  assert.deepEqual(canvasPoint(100, 50, rect, 640, 240), { x: 0, y: 0 });
});

test('progress counts the planned trials and estimates the time from the median trial', () => {
  const plan = Array.from({ length: 24 }, (_, i) => ({ trial: i + 1 }));
  assert.equal(progressText(1, plan, []), 'Trial 1 of 24');
  assert.equal(progressText(3, plan, [6000, 5000, 60000]), 'Trial 3 of 24 · about 3 minutes left');
  assert.equal(progressText(24, plan, [5000]), 'Trial 24 of 24 · less than a minute left');
  assert.equal(progressText(23, plan, [30000]), 'Trial 23 of 24 · about 1 minute left');
});

test('phones and tablets are told apart from computers', () => {
  const android = 'Mozilla/5.0 (Linux; Android 14; Pixel 8) AppleWebKit/537.36 Chrome/120 Mobile Safari/537.36';
  const desktop = 'Mozilla/5.0 (X11; Linux x86_64) AppleWebKit/537.36 (KHTML, like Gecko) Chrome/120 Safari/537.36';
  const ipad = 'Mozilla/5.0 (Macintosh; Intel Mac OS X 10_15_7) AppleWebKit/605.1.15 Version/17.2 Safari/605.1.15';
  assert.equal(isMobile(android, undefined, 5), true);
  assert.equal(isMobile(desktop, { mobile: false }, 0), false);
  assert.equal(isMobile(desktop, { mobile: true }, 0), true);
  assert.equal(isMobile(ipad, undefined, 5), true);  // iPadOS says Macintosh, with touch
  assert.equal(isMobile(ipad, undefined, 0), false);
  assert.equal(isMobile(desktop, undefined, 10), false);  // a touch screen on a computer
});
