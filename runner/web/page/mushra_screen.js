import { mushraGrid, mushraLabel, mushraReady } from './logic.js';

// A MUSHRA trial (ITU-R BS.1534, taken over for video): the labelled reference and the
// hidden clips (labelled A, B, ... in the order the server drew) in one grid on the
// canvas, looping in lockstep: every refresh draws frame k of every clip, or, while one
// of them lacks frame k, none (the clips wait for it together rather than drop it, so a
// slow machine plays slower and every frame is shown). One Play / Pause button and one
// scrubber move them all; under the grid a 0-100 slider per question and clip (arrow keys
// once it has focus; a finger or the mouse). A clip counts as played through once every
// frame of a loop of it has been shown (all clips are on screen at once: they are played
// together); Submit opens once each is played through and every slider has been moved.
//
// mushraTrial(canvas, reference, clips, opt) resolves with { ratings (question by
// question, clip by clip in the order shown: {value, first_move_s, submit_s, plays,
// watched}), plays, watched, timing }; opt: { periodMs, hold, questions, stats,
// background, playThrough (false: a clip may be rated before it has played through),
// seek(clip, f, cycle), ahead(clip, m) }.
const KEEP_AHEAD = 40;  // a ring's frames kept past the one shown (the worker's 8 + 16, and some)

export function mushraTrial(canvas, reference, clips, opt) {
  const tiles = [reference, ...clips];
  const w = reference.width, h = reference.height;
  const grid = mushraGrid(tiles.length, w, h);
  const n = Math.min(...tiles.map((c) => c.count));
  const ctx = canvas.getContext('2d', { alpha: false });
  canvas.width = grid.width;
  canvas.height = grid.height;
  const scale = Math.min(1, (0.96 * innerWidth) / grid.width, (0.62 * innerHeight) / grid.height);
  canvas.style.width = Math.floor(grid.width * scale) + 'px';
  canvas.style.height = Math.floor(grid.height * scale) + 'px';
  ctx.fillStyle = opt.background || '#6b6b73';
  ctx.fillRect(0, 0, grid.width, grid.height);
  grid.tiles.forEach((r, i) => tileLabel(ctx, i === 0 ? 'Reference' : mushraLabel(i - 1), r, grid.band));
  const ui = controls(clips, opt.questions, n, opt.playThrough !== false);
  const stats = opt.stats;
  stats.drawn = 0;
  const seen = clips.map(() => new Set()), plays = clips.map(() => 0), best = clips.map(() => 0);
  const through = Math.ceil(0.98 * n);  // frames of a loop that make a play (mushraReady's share)
  // pos: movie frames since the trial's start (loops counted), k = floor(pos) mod n.
  let pos = 0, shown = -1, waiting = false, lastTs = null, raf = 0, playing = true;
  let late = 0, refreshes = 0, maxGap = 0;
  const work = [];
  const watched = (i) => Math.max(best[i], seen[i].size / n);
  const closeFar = (k) => {  // a ring keeps the frames just ahead of the one shown
    for (const c of tiles) {
      if (!c.ring) continue;
      c.frames.forEach((f, j) => {
        if (f && j !== k && (j - k + n) % n > KEEP_AHEAD) { f.close(); c.frames[j] = undefined; }
      });
    }
  };
  const step = (ts) => {
    const t0 = performance.now();
    if (lastTs !== null) {
      const gap = ts - lastTs;
      maxGap = Math.max(maxGap, gap);
      refreshes += Math.max(1, Math.round(gap / opt.periodMs));
      if (gap > 1.5 * opt.periodMs) late += Math.round(gap / opt.periodMs) - 1;
      if (playing && !waiting)  // one movie frame at most a refresh: none is skipped
        pos = Math.min(pos + gap / (opt.periodMs * opt.hold), Math.floor(pos) + 1);
    }
    lastTs = ts;
    const m = Math.floor(pos), k = m % n;
    if (k !== shown) {
      waiting = !tiles.every((c) => c.frames[k]);  // the clips wait for frame k together
      if (waiting) stats.waits = (stats.waits || 0) + 1;
    }
    if (k !== shown && !waiting) {
      tiles.forEach((c, i) => ctx.drawImage(c.frames[k], grid.tiles[i].x, grid.tiles[i].y, w, h));
      shown = k;
      stats.drawn += 1;
      stats.lastK = k;
      stats.lastM = m;
      clips.forEach((c, i) => {
        seen[i].add(k);
        if (seen[i].size >= through) {  // played through once more: 0.98 of a loop's frames shown
          plays[i] += 1;
          best[i] = Math.max(best[i], seen[i].size / n);
          seen[i].clear();
        }
      });
      for (const c of tiles) opt.ahead(c, m);
      closeFar(k);
      ui.update(clips.map((c, i) => watched(i)), k);
    }
    work.push(performance.now() - t0);
    raf = requestAnimationFrame(step);
  };
  ui.onToggle(() => { playing = !playing; return playing; });
  ui.onScrub((f) => {  // every clip to frame f: a ring decodes again from its key frame before f
    const loop = Math.floor(pos / n);
    pos = loop * n + f;
    shown = -1;
    waiting = false;
    for (const c of tiles) if (c.ring) opt.seek(c, f, loop);
    closeFar(f);
    stats.scrubs = (stats.scrubs || 0) + 1;
  });
  raf = requestAnimationFrame(step);
  return ui.submitted.then((r) => {
    cancelAnimationFrame(raf);
    work.sort((a, b) => a - b);
    const ratings = r.values.flatMap((perClip, q) => perClip.map((v, i) => ({
      value: v, first_move_s: Math.min(r.moved[q][i], r.at), submit_s: r.at, plays: plays[i],
      watched: Math.min(1, watched(i)) })));
    return { ratings, plays: Math.max(1, Math.min(...plays)), watched: Math.min(...clips.map((c, i) => Math.min(1, watched(i)))),
             timing: { refreshes_shown: refreshes, refreshes_dropped: late, interval_ms_max: maxGap,
                       work_ms_median: work[Math.floor(work.length / 2)] || 0 } };
  });
}

// A tile's label in the band above it: white on the background, centred.
function tileLabel(ctx, text, r, band) {
  ctx.font = `${Math.round(0.6 * band)}px "DejaVu Sans", sans-serif`;
  ctx.textAlign = 'center';
  ctx.textBaseline = 'middle';
  ctx.fillStyle = '#ffffff';
  ctx.fillText(text, r.x + r.w / 2, r.y - band / 2);
}

// The controls under the grid: Play / Pause, the scrubber, per question a slider per clip,
// Submit. update(watched, k) shows each clip's share played and moves the scrubber.
function controls(clips, questions, n, playThrough) {
  const screen = document.getElementById('screen');
  screen.hidden = false;
  screen.textContent = '';
  screen.classList.add('mushra');
  document.getElementById('pair').classList.add('mushra');
  const el = (tag, props, kids) => { const e = Object.assign(document.createElement(tag), props || {}); for (const k of kids || []) e.append(k); return e; };
  const onset = performance.now();
  const values = questions.map(() => clips.map(() => null)), moved = questions.map(() => clips.map(() => null));
  const toggle = el('button', { type: 'button', id: 'mushra-play', textContent: 'Pause' });
  const scrub = el('input', { type: 'range', id: 'mushra-scrub', min: 0, max: n - 1, step: 1, value: 0 });
  const submit = el('button', { type: 'button', id: 'rating-submit', textContent: 'Submit', disabled: true });
  const played = clips.map((c, i) => el('span', { className: 'played', id: 'mushra-played-' + mushraLabel(i) }));
  let watchedNow = clips.map(() => 0), scrubbing = false;
  const ready = () => { submit.disabled = !mushraReady(values, watchedNow, playThrough); };
  const form = el('div', { className: 'rating mushra' }, [el('div', { className: 'buttons' }, [toggle, scrub])]);
  questions.forEach((q, qi) => {
    const box = el('fieldset', { className: 'rating-question' }, [el('legend', { textContent: q.prompt })]);
    clips.forEach((c, i) => {
      const input = el('input', { type: 'range', min: q.scale.min, max: q.scale.max, step: 'any',
                                  id: `rating-${q.id}-${mushraLabel(i)}`, value: (q.scale.min + q.scale.max) / 2 });
      const rate = () => {  // a move, or a click or tap that leaves the slider where it was
        values[qi][i] = Number(input.value);
        if (moved[qi][i] === null) moved[qi][i] = (performance.now() - onset) / 1000;
        ready();
      };
      input.addEventListener('input', rate);
      input.addEventListener('pointerup', rate);
      box.append(el('div', { className: 'slider' }, [el('b', { textContent: mushraLabel(i) }),
        el('span', { textContent: q.scale.labels[0] }), input, el('span', { textContent: q.scale.labels[1] }),
        qi === 0 ? played[i] : el('span')]));
    });
    form.append(box);
  });
  form.append(el('div', { className: 'buttons' }, [submit]));
  screen.append(form);
  let onToggle = () => true, onScrub = () => {};
  toggle.addEventListener('click', () => { toggle.textContent = onToggle() ? 'Pause' : 'Play'; });
  scrub.addEventListener('pointerdown', () => { scrubbing = true; });
  scrub.addEventListener('pointerup', () => { scrubbing = false; });
  scrub.addEventListener('input', () => onScrub(Number(scrub.value)));
  const keys = (e) => {
    if (e.key === ' ' && e.target.tagName !== 'BUTTON') { e.preventDefault(); toggle.click(); }
  };
  window.addEventListener('keydown', keys, true);
  const submitted = new Promise((resolve) => {
    submit.addEventListener('click', () => {
      window.removeEventListener('keydown', keys, true);
      screen.classList.remove('mushra');
      document.getElementById('pair').classList.remove('mushra');
      resolve({ values, moved, at: (performance.now() - onset) / 1000 });
    });
  });
  return {
    submitted,
    onToggle: (f) => { onToggle = f; },
    onScrub: (f) => { onScrub = f; },
    update: (watched, k) => {
      watchedNow = watched;
      watched.forEach((x, i) => { played[i].textContent = x >= 0.98 ? 'played' : Math.floor(100 * x) + ' %'; });
      if (!scrubbing) scrub.value = k;
      ready();
    },
  };
}

// For the browser tests: per tile, the frame of its clip the canvas shows (the best match
// of a 32-pixel-wide thumbnail among the frames seen so far) and how far frame `at` is
// from it.
export function identifyTiles(canvas, tiles, at) {
  const grid = mushraGrid(tiles.length, tiles[0].width, tiles[0].height);
  const side = 32, tall = Math.round((side * tiles[0].height) / tiles[0].width);
  const c = new OffscreenCanvas(side, tall), g = c.getContext('2d', { willReadFrequently: true });
  const thumb = (src, r) => { g.drawImage(src, r.x, r.y, r.w, r.h, 0, 0, side, tall); return g.getImageData(0, 0, side, tall).data; };
  return tiles.map((clip, i) => {
    clip.thumbs = clip.thumbs || [];
    clip.frames.forEach((f, j) => { if (f && !clip.thumbs[j]) clip.thumbs[j] = thumb(f, { x: 0, y: 0, w: clip.width, h: clip.height }); });
    const shown = thumb(canvas, grid.tiles[i]);
    let k = -1, min = Infinity, atDiff = Infinity;
    clip.thumbs.forEach((t, j) => {
      if (!t) return;
      let d = 0;
      for (let p = 0; p < t.length; p += 4) d += Math.abs(t[p] - shown[p]) + Math.abs(t[p + 1] - shown[p + 1]);
      d /= side * tall;
      if (d < min) { min = d; k = j; }
      if (j === at) atDiff = d;
    });
    return { k, diff: min, atDiff };
  });
}
