// The page's pure parts, without the DOM, unit-tested with Node's test runner
// (tests/web/page_logic_test.mjs): the lockstep frame arithmetic, retry and backoff, the
// pair's size in visual angle, and what a step of the session shows.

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
    const ticks = Math.max(1, Math.round(gap / periodMs));
    if (gap > 1.5 * periodMs) out.dropped += ticks - 1;
    out.tick += ticks;
    out.maxGap = Math.max(out.maxGap, gap);
  }
  out.last = ts;
  out.m = Math.floor(out.tick / hold);
  out.k = out.m % n;
  return out;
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

// The text a step of the session shows (the server's text, with a fallback for a break).
export function stepText(step) {
  if (step.kind === 'break') return step.text || 'Break. Press any key.';
  return step.text || '';
}

// Whether a step is one of the trial loop's (a trial, or the break before one).
export function inTrials(step) {
  return step.kind === 'trial' || step.kind === 'break';
}

// The DOM key value of a protocol's key name (LEFT, RIGHT, A, ...).
const KEY_NAMES = { LEFT: 'ArrowLeft', RIGHT: 'ArrowRight', UP: 'ArrowUp', DOWN: 'ArrowDown',
                    SPACE: ' ', ENTER: 'Enter' };
export function domKey(name) {
  return KEY_NAMES[name] || name.toUpperCase();
}
