// The page's rating trials (logic.js): the rating screen's choices for P.910's scales and
// a slider, the one-clip layout, the body an answered rating trial posts, and a MUSHRA
// trial's grid, labels and when it may be submitted.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { clipAt, isRatingDesign, mushraGrid, mushraLabel, mushraReady, ratingBody, ratingChoices, trialLayout }
  from '../../runner/web/page/logic.js';

const ACR = { kind: 'categories', lowest: 1, points: 5, labels: ['Bad', 'Poor', 'Fair', 'Good', 'Excellent'] };

test('an ACR scale is offered highest first, each point with its digit', () => {
  const c = ratingChoices(ACR);
  assert.deepEqual(c.points.map((p) => [p.value, p.label, p.key]),
                   [[5, 'Excellent', '5'], [4, 'Good', '4'], [3, 'Fair', '3'], [2, 'Poor', '2'], [1, 'Bad', '1']]);
  const zeroBased = ratingChoices({ kind: 'categories', lowest: 0, points: 3, labels: ['none', 'some', 'all'] });
  assert.deepEqual(zeroBased.points.map((p) => [p.value, p.key]), [[2, '3'], [1, '2'], [0, '1']]);
  const eleven = ratingChoices({ kind: 'categories', lowest: 0, points: 11, labels: Array(11).fill('x') });
  assert.equal(eleven.points[0].key, null);  // no digit for an 11-point scale
});

test('a slider is offered with its range and the labels of its ends', () => {
  assert.deepEqual(ratingChoices({ kind: 'slider', min: 0, max: 100, labels: ['Bad', 'Excellent'] }),
                   { slider: { min: 0, max: 100, low: 'Bad', high: 'Excellent' } });
});

test('a rating design shows one clip, which no click chooses', () => {
  for (const kind of ['acr', 'dcr']) {
    assert.equal(isRatingDesign({ kind }), true);
    const l = trialLayout({ kind }, 480, 640);
    assert.deepEqual([l.width, l.height, l.right, l.reference], [480, 640, null, null]);
    assert.equal(clipAt(l, 10, 10), 'left');  // the player ignores clicks while it plays once
  }
  assert.equal(isRatingDesign({ kind: 'pairs' }), false);
});

test('a rating trial posts its ratings, plays and share watched, and no choice', () => {
  const body = ratingBody({ session: 3, trial: 2, expression: 'Happy', a_left: true },
                          [{ value: 4, first_move_s: 0.4, submit_s: 1.2 }], 2, 1.3);
  assert.deepEqual(body, { session: 3, trial: 2, expression: 'Happy', a_left: true,
                           ratings: [{ value: 4, first_move_s: 0.4, submit_s: 1.2 }], plays: 2, watched: 1 });
  assert.equal('response' in body, false);
  assert.throws(() => ratingBody({}, [], 1, 1));
});

test('a MUSHRA trial\'s 7 tiles lie 4 a row under their labels, none overlapping', () => {
  const g = mushraGrid(7, 480, 640);
  assert.equal(g.tiles.length, 7);
  assert.deepEqual(g.tiles.slice(0, 5).map((t) => [t.x, t.y]), [[10, 64], [500, 64], [990, 64], [1480, 64], [10, 768]]);
  assert.equal(g.width, 10 + 4 * 490);
  assert.equal(g.height, 2 * (640 + 64) + 10);
  for (const a of g.tiles)
    for (const b of g.tiles)
      if (a !== b) assert.ok(a.x + a.w <= b.x || b.x + b.w <= a.x || a.y + a.h <= b.y || b.y + b.h <= a.y);
  assert.equal(isRatingDesign({ kind: 'mushra' }), true);
  assert.deepEqual([0, 1, 5].map(mushraLabel), ['A', 'B', 'F']);
});

test('a MUSHRA trial is submitted once every slider moved and every clip played through', () => {
  assert.equal(mushraReady([[10, 20]], [1, 1]), true);
  assert.equal(mushraReady([[10, null]], [1, 1]), false);
  assert.equal(mushraReady([[10, 20]], [1, 0.5]), false);
  assert.equal(mushraReady([[10, 20], [30, 40]], [0.98, 0.99]), true);
  assert.equal(mushraReady([[10, 20]], [0.1, 0], false), true);  // play_through = false
});
