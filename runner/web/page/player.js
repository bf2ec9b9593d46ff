import { advance, canvasPoint, clipAt, questionAnswer } from './logic.js';

// Lockstep playback of a stimulus pair on one canvas.
// loadClip(): a whole MP4 (already downloaded) is demuxed and decoded into ImageBitmaps
// in the decoder worker (decoder.js), before the trial starts. play(): every display refresh (requestAnimationFrame) draws frame k of every
// clip of the trial (a pair side by side, or an XAB trial's two candidates and reference
// as logic.js trialLayout places them), k = floor(refresh / hold) mod n, where hold is
// refreshes per movie frame; refreshes are counted from the rAF timestamps, so a late
// callback skips ahead (and counts the refreshes it dropped) instead of slowing the
// movie. Every clip always shows the same k. A trial asks its questions in turn (their
// prompts in the question band, one after the other, while the clips play on). Key times
// are event.timeStamp - onset, where onset is the timestamp of the refresh that drew frame 0
// (the first question) or the refresh that first showed the question's prompt (the others);
// both are on performance.now()'s clock.
export const Player = (() => {
  // The clip of a downloaded MP4, decoded to ImageBitmaps in the decoder worker as it is
  // needed: loadClip(buffer, head) resolves once the clip's first `head` frames are in
  // (all when head is left out) with { width, height, count (frames), frames (filled in
  // as they come), timing, duration_s, done (a promise: every frame in) }; more(clip)
  // asks for the rest, release(clip) stops its decoding and frees its frames.
  let worker = null, nextId = 0;
  const clips = new Map();
  function onMessage(e) {
    const d = e.data, c = clips.get(d.id);
    if (!c) { if (d.frame) d.frame.close(); return; }
    if (d.error) { clips.delete(d.id); c.fail(new Error(d.error)); return; }
    if (d.meta) {
      Object.assign(c.clip, d.meta);
      c.clip.frames = new Array(d.meta.count);
    } else if (d.frame) {
      const clip = c.clip;
      if (d.cycle === 0 && clip.frames[d.index] === undefined) clip.decoded += 1;
      if (clip.frames[d.index]) clip.frames[d.index].close();  // a ring's slot, shown before
      const keep = c.keep && d.index < (clip.loop || clip.count);
      if (!keep) d.frame.close();
      clip.frames[d.index] = keep ? d.frame : c.keep ? undefined : null;  // null: decoded, not kept
    } else if (d.done) {
      clips.delete(d.id);
      c.clip.complete = true;
      c.allIn();
    }
    if (!c.started && c.clip.frames && (c.clip.complete || c.clip.decoded >= Math.min(c.head, c.clip.count))) {
      c.started = true;
      c.ready(c.clip);
    }
  }
  // The bytes a trial's clips may take as bitmaps before they are decoded as rings (a few
  // frames ahead of the one shown, again on every loop) instead of whole: a pair of
  // 132-frame 480 x 640 clips (324 MB) is kept whole, MUSHRA's seven 10 s clips are rings.
  const TRIAL_BUDGET_BYTES = 400e6;
  // keep false: every frame closed as it comes (the device check times the decoding).
  function loadClip(buffer, head = Infinity, budget = TRIAL_BUDGET_BYTES / 2, keep = true) {
    if (!worker) {
      worker = new Worker('/static/decoder.js');
      worker.onmessage = onMessage;
    }
    const id = nextId++;
    const clip = { id, frames: null, decoded: 0, complete: false };
    return new Promise((resolve, reject) => {
      let allIn = null;
      clip.done = new Promise((r, j) => { allIn = r; clip.failDone = j; });
      clip.done.catch(() => {});
      clips.set(id, { clip, head, keep, started: false, ready: resolve, allIn: () => allIn(clip),
                      fail: (err) => { reject(err); clip.failDone(err); } });
      worker.postMessage({ id, buffer, want: head, budget }, [buffer]);
    });
  }

  // The rest of the clip's frames, as it plays in a trial that loops after `loop` frames.
  function more(clip, loop) {
    if (clip.ring) clip.loop = loop;
    if (!clip.complete && worker) worker.postMessage({ id: clip.id, want: Infinity, loop });
  }

  // A ring's playhead: movie frame `m` of its trial (loops counted) is on screen.
  function ahead(clip, m) {
    if (worker && clip.ring) worker.postMessage({ id: clip.id, playhead: m });
  }

  // A ring decoded again from frame f, as loop `cycle` of its trial (a MUSHRA scrubber).
  function seek(clip, f, cycle) {
    if (worker && clip.ring) worker.postMessage({ id: clip.id, seek: f, cycle });
  }

  // Whether a trial's clips can be shown again from their first frame as they are (a
  // ring's first frames are gone once shown: it is loaded again).
  function replayable(clips) { return clips.every((c) => !c.ring); }

  function release(clip) {
    if (!clip.complete && worker) worker.postMessage({ id: clip.id, cancel: true });
    clips.delete(clip.id);
    for (const b of clip.frames || []) if (b) b.close();
    clip.frames = [];
  }

  // The refresh period (ms): the median of `count` rAF intervals.
  function measureRefresh(count = 90) {
    return new Promise((resolve) => {
      const t = [];
      const step = (ts) => {
        t.push(ts);
        if (t.length <= count) return requestAnimationFrame(step);
        const d = t.slice(1).map((x, i) => x - t[i]).sort((a, b) => a - b);
        resolve(d[Math.floor(d.length / 2)]);
      };
      requestAnimationFrame(step);
    });
  }

  // The photodiode patch ([display] photodiode): a square at the canvas's top-left
  // corner, 1/12 of the clip's height (at least 16 pixels of the canvas).
  function patchSide(h) { return Math.max(16, Math.round(h / 12)); }

  // A trial's text (its question, the reference's label): white letters 0.6 of the band
  // high with a dark shadow, centred in the band, shrunk to fit its width.
  function label(ctx, text, band) {
    let px = Math.round(0.6 * band.h);
    ctx.font = `${px}px "DejaVu Sans", sans-serif`;
    const width = ctx.measureText(text).width;
    if (width > 0.96 * band.w) { px = Math.floor((px * 0.96 * band.w) / width); ctx.font = `${px}px "DejaVu Sans", sans-serif`; }
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    const off = Math.max(1, Math.round(band.h / 26)), x = band.x + band.w / 2, y = band.y + band.h / 2;
    ctx.fillStyle = '#000000';
    ctx.fillText(text, x + off, y + off);
    ctx.fillStyle = '#ffffff';
    ctx.fillText(text, x, y);
  }

  // The question band showing `prompt` on the background.
  function drawPrompt(ctx, layout, opt, prompt) {
    const b = layout.question;
    ctx.fillStyle = opt.background || '#6b6b73';
    ctx.fillRect(b.x, b.y, b.w, b.h);
    if (prompt) label(ctx, prompt, b);
  }

  // The canvas before a trial's first frame: the background, the first question, the
  // reference's label and its frame (a white line of 3 canvas pixels at 480 px high).
  function drawGround(ctx, layout, opt) {
    ctx.fillStyle = opt.background || '#6b6b73';
    ctx.fillRect(0, 0, layout.width, layout.height);
    if (layout.question) drawPrompt(ctx, layout, opt, opt.prompts[0]);
    if (layout.reference) {
      const r = layout.reference, t = Math.max(2, Math.round(r.h / 160));
      ctx.fillStyle = '#ffffff';
      ctx.fillRect(r.x - t, r.y - t, r.w + 2 * t, r.h + 2 * t);
      label(ctx, 'Reference', layout.label);
    }
  }

  // Plays until every question of the trial is answered with one of `keys` (DOM key values
  // -> 'left' | 'right') or a click or tap on a candidate, or until a key that maps to 'escape' (at any question: the whole
  // trial is shown again after the pause). clips: { left, right, reference } (reference
  // only in an XAB trial); opt.layout where they go (logic.js trialLayout), opt.prompts
  // the questions' prompts in order (logic.js trialPrompts; the band shows each in turn),
  // opt.background the colour around them. Every refresh draws frame k of every clip.
  // Returns { answer (the first question's, or 'escape'), rt_s, answers (one
  // questionAnswer per question, in order), refreshes_shown, refreshes_dropped,
  // interval_ms_max, work_ms_median, key_ms (the last key), onset_ms (frame 0) }; the
  // counts run to the last answer. opt.stats.asked: the question whose prompt is shown.
  function play(canvas, clips, opt) {
    const ctx = canvas.getContext('2d', { alpha: false });
    const { left, right, reference } = clips, layout = opt.layout;
    const shownClips = [[left, layout.left]];
    if (right && layout.right) shownClips.push([right, layout.right]);  // a rating trial: one clip
    if (reference) shownClips.push([reference, layout.reference]);
    const w = left.width, h = left.height;
    const n = Math.min(...shownClips.map(([c]) => c.count));
    canvas.width = layout.width;
    canvas.height = layout.height;
    const plain = !reference && !layout.question;  // a pair: the clips fill the canvas
    if (!plain) drawGround(ctx, layout, opt);
    const stats = opt.stats;  // across trials: { drawn, lastK, asked } (read by the tests)
    const prompts = opt.prompts && opt.prompts.length ? opt.prompts : [''];
    stats.asked = 0;
    return new Promise((resolve) => {
      let clock = { onset: null }, shown = -1, shownM = 0, raf = 0, patch = -1, underruns = 0, closedTo = 0, aheadM = -1;
      const rings = shownClips.filter(([clip]) => clip.ring);
      // The question asked (its index) and when its prompt was first shown (null: not yet).
      let asked = 0, askedSince = null, promptShown = 0;
      const answers = [], work = [];
      // opt.sound (sound.js trialSound), when the trial plays sound: frame 0 waits
      // sound.lead refreshes (the canvas shows its ground) so that the sound, started at
      // the first of them, can meet it; sound.frame0(onset) once frame 0 is drawn.
      let leadUntil = opt.sound ? null : -Infinity;
      const step = (ts) => {
        if (leadUntil === null) {
          leadUntil = ts + (opt.sound.lead - 0.5) * opt.periodMs;
          opt.sound.begin(ts + opt.sound.lead * opt.periodMs);
        }
        if (ts < leadUntil) { raf = requestAnimationFrame(step); return; }
        const t0 = performance.now();
        const first = clock.onset === null;
        clock = advance(clock, ts, opt.periodMs, opt.hold, n);
        if (first && opt.sound) opt.sound.frame0(clock.onset);
        const { m, k } = clock;
        if (promptShown !== asked) {  // the next question, in the first question's place
          if (layout.question) drawPrompt(ctx, layout, opt, prompts[asked]);
          promptShown = asked;
          patch = -1;  // the band lies under the photodiode's corner
        }
        if (askedSince === null) { askedSince = ts; stats.asked = asked; }
        if (rings.length && m !== aheadM) {  // a ring's frames before the one on screen go, and its
          const upTo = Math.min(m, shownM);    // worker decodes on from m, drawn or not
          for (const [clip] of rings) {
            for (let pos = closedTo; pos < upTo; ++pos) {
              const j = pos % n;
              if (j !== shown && clip.frames[j]) { clip.frames[j].close(); clip.frames[j] = undefined; }
            }
            ahead(clip, m);
          }
          closedTo = Math.max(closedTo, upTo);
          aheadM = m;
        }
        if (k !== shown && shownClips.every(([clip]) => clip.frames[k])) {  // the same k in every clip
          for (const [clip, r] of shownClips) ctx.drawImage(clip.frames[k], r.x, r.y, w, h);
          shown = k;
          shownM = m;
          patch = -1;
        } else if (k !== shown) {
          underruns += 1;  // frame k not decoded yet: the last one stays, the refresh is lost
        }
        if (opt.once && m >= n) {  // one pass of the clip (a rating trial's), to its end
          finish('end', ts);
          return;
        }
        if (opt.photodiode && patch !== shownM % 2) {  // white on even frames, black on odd
          patch = shownM % 2;
          ctx.fillStyle = patch === 0 ? '#ffffff' : '#000000';
          ctx.fillRect(0, 0, patchSide(h), patchSide(h));
        }
        stats.drawn += 1;
        stats.lastK = shown;  // what the canvas shows (k, unless frame k was not decoded)
        stats.lastM = shownM;
        work.push(performance.now() - t0);
        raf = requestAnimationFrame(step);
      };
      // An answer ('left' | 'right' | 'escape') at `ms` (the event's timeStamp), by `how`
      // ('key', 'mouse', 'touch', 'pen'): the trial ends once every question has one.
      const answerWith = (answer, ms, how) => {
        if (answer !== 'escape' && answer !== 'cut') {
          if (askedSince === null) return;  // the next prompt is not on screen yet
          answers.push({ ...questionAnswer(answer, ms, askedSince), by: how });
          if (answers.length < prompts.length) { asked += 1; askedSince = null; return; }
        }
        finish(answer, ms);
      };
      // The end of the trial's playing: an answer, escape, 'cut' (a rating trial's clip cut
      // short) or 'end' (opt.once: played to its end); `watched` the share of one pass seen.
      const finish = (answer, ms) => {
        cancelAnimationFrame(raf);
        window.removeEventListener('keydown', onKey, true);
        canvas.removeEventListener('pointerdown', onPointer);
        if (opt.sound) opt.sound.stop();
        work.sort((a, b) => a - b);
        const first = answers.length ? answers[0] : { response: answer, rt_s: 0 };
        resolve({ answer: first.response, rt_s: first.rt_s, answers, key_ms: ms,
                  watched: Math.min(1, (clock.m === undefined ? 0 : clock.m + 1) / n),
                  onset_ms: clock.onset, refreshes_shown: clock.tick + 1, refreshes_dropped: clock.dropped + underruns,
                  decoder_underruns: underruns,
                  interval_ms_max: clock.maxGap, work_ms_median: work[Math.floor(work.length / 2)] || 0 });
      };
      const onKey = (e) => {
        if (e.repeat || clock.onset === null) return;
        const answer = opt.keys[e.key.length === 1 ? e.key.toUpperCase() : e.key];
        if (!answer) return;
        e.preventDefault();
        answerWith(answer, e.timeStamp, 'key');
      };
      // A click or a tap on a candidate chooses it (pointer events: mouse, touch and pen).
      const onPointer = (e) => {
        if (clock.onset === null || !e.isPrimary || opt.once) return;
        const p = canvasPoint(e.clientX, e.clientY, canvas.getBoundingClientRect(), canvas.width, canvas.height);
        const side = clipAt(layout, p.x, p.y);
        if (!side) return;
        e.preventDefault();
        answerWith(side, e.timeStamp, e.pointerType || 'mouse');
      };
      window.addEventListener('keydown', onKey, true);
      canvas.addEventListener('pointerdown', onPointer);
      raf = requestAnimationFrame(step);
    });
  }

  // For tests: which frame of each clip the canvas shows now (the best match by mean
  // absolute difference on a 32-pixel-wide thumbnail), beside the frame `at` (the one
  // last drawn). Each clip's thumbnails are made once, on the first call.
  const side = 32;
  function thumbnail(g, src, sx, w, h, tall) {
    g.drawImage(src, sx, 0, w, h, 0, 0, side, tall);
    return g.getImageData(0, 0, side, tall).data;
  }
  function identifyShown(canvas, left, right, at) {
    const tall = Math.round((side * left.height) / left.width);
    const c = new OffscreenCanvas(side, tall), g = c.getContext('2d', { willReadFrequently: true });
    const thumbs = (clip) => {  // made once per frame, as the frames come in
      clip.thumbs = clip.thumbs || [];
      clip.frames.forEach((f, i) => { if (f && !clip.thumbs[i]) clip.thumbs[i] = thumbnail(g, f, 0, clip.width, clip.height, tall); });
      return clip.thumbs;
    };
    // The photodiode patch covers the left clip's corner: its pixels are not compared.
    const ps = Math.ceil((patchSide(left.height) * side) / left.width) + 1;
    const skip = (j, clip) => clip === left && (j / 4) % side < ps && Math.floor(j / 4 / side) < ps;
    const best = (shown, clip) => {
      let k = -1, min = Infinity, atDiff = Infinity;
      thumbs(clip).forEach((t, i) => {
        let d = 0;
        for (let j = 0; j < t.length; j += 4)
          if (!skip(j, clip)) d += Math.abs(t[j] - shown[j]) + Math.abs(t[j + 1] - shown[j + 1]);
        if (d < min) { min = d; k = i; }
        if (i === at) atDiff = d;
      });
      return { k, diff: min / (side * tall), atDiff: atDiff / (side * tall) };
    };
    const sd = (px) => { let s = 0, s2 = 0; for (let j = 0; j < px.length; j += 4) { s += px[j]; s2 += px[j] * px[j]; }
      const m = s / (px.length / 4); return Math.sqrt(s2 / (px.length / 4) - m * m); };
    const l = thumbnail(g, canvas, 0, left.width, left.height, tall);
    const r = thumbnail(g, canvas, left.width, left.width, left.height, tall);
    const patch = canvas.getContext('2d').getImageData(1, 1, 1, 1).data[0];
    return { left: best(l, left), right: best(r, right), leftSd: sd(l), rightSd: sd(r), patch };
  }

  return { loadClip, more, ahead, seek, replayable, release, measureRefresh, play, identifyShown,
           TRIAL_BUDGET_BYTES };
})();
