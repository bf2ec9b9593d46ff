import { afterPause, backoffMs, domKey, inTrials, isFinal, isRatingDesign, progressText, ratingBody, shownDegrees,
  trialBody, trialLayout, trialPrompts, trialSizePx } from './logic.js';
import { rateScreen } from './rating_screen.js';
import { identifyTiles, mushraTrial } from './mushra_screen.js';
import { consent, deviceCheck, soundSetup } from './before_trials.js';
import { audioStartS, hasSound, soundClip, soundRate } from './audio_sync.js';
import { Player } from './player.js';
import { Sound } from './sound.js';
import { Screens } from './screens.js';

// The participant's session: join, the device check, consent, instructions, calibration,
// the trials in lockstep (answered by key, click or tap; "trial N of M" above them),
// block breaks, the questionnaire, the completion code. A trial asks the design's
// questions in turn while its clips play, and posts their answers together (logic.js
// trialBody); Escape at any of them pauses the trial. Each answered trial is kept in
// localStorage and POSTed with its trial number as the idempotency key, retried with
// backoff until the server acknowledges it; the next trial starts only then, so a reload,
// a lost connection or a server restart resumes at the first unanswered trial.
const state = { phase: 'loading', trial: 0, acked: 0, stats: { drawn: 0, lastK: -1 }, loadMs: [], gapMs: [],
                trialMs: [], ackMs: [], answeredBy: [], audioOffsets: [], sound: Sound.state };
state.identifyShown = Player.identifyShown;  // for the browser tests' canvas read-backs
state.identifyTiles = identifyTiles;
window.facestudy = state;  // the one window global: the browser tests read it

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

class Refused extends Error {}

// One API request: retried on network errors, 5xx and 429 with exponential backoff;
// another 4xx is final (Refused, with the server's line).
async function api(name, body, token) {
  const status = document.getElementById('status');
  for (let attempt = 0; ; ++attempt) {
    let res = null;
    try {
      const headers = { 'Content-Type': 'application/json' };
      if (token) headers.Authorization = 'Bearer ' + token;
      res = await fetch('/api/' + name, { method: 'POST', headers, body: JSON.stringify(body),
                                          cache: 'no-store' });
    } catch (e) { res = null; }
    if (res && res.ok) { status.hidden = true; return res.json(); }
    if (res && isFinal(res.status)) throw new Refused((await res.text()).trim());
    status.hidden = false;
    status.textContent = 'Connection to the study lost: retrying… (nothing is lost)';
    state.retries = (state.retries || 0) + 1;
    await sleep(backoffMs(attempt));
  }
}

async function download(url) {
  for (let attempt = 0; ; ++attempt) {
    try {
      const res = await fetch(url, { cache: 'force-cache' });
      if (res.ok) return res.arrayBuffer();
      if (res.status === 404) throw new Refused('movie ' + url + ' is not on the server');
    } catch (e) { if (e instanceof Refused) throw e; }
    await sleep(backoffMs(attempt));
  }
}

function joinBody() {
  const q = new URLSearchParams(location.search), body = {};
  if (q.get('PROLIFIC_PID')) {
    for (const k of ['PROLIFIC_PID', 'STUDY_ID', 'SESSION_ID']) if (q.get(k)) body[k] = q.get(k);
  } else if (q.get('participant')) {
    body.participant = q.get('participant');
    if (q.get('sig')) body.sig = q.get('sig');  // a signed link (facestudy links)
  }
  return body;
}

function sizeCanvas(canvas, layout, clipW, proto, calib) {
  const size = trialSizePx(layout, clipW, proto, calib, window.innerWidth, window.innerHeight);
  canvas.style.width = size.width + 'px';
  canvas.style.height = size.height + 'px';
}

async function calibrate(proto, key) {
  const saved = JSON.parse(localStorage.getItem(key + ':calibration') || 'null');
  if (saved) return saved;
  const c = {};
  if (proto.card_calibration) c.pxPerMm = await Screens.cardCalibration();
  if (proto.virtual_chinrest) c.distanceCm = await Screens.blindSpot(c.pxPerMm);
  if (!c.distanceCm && proto.viewing_distance_cm > 0) c.distanceCm = proto.viewing_distance_cm;
  localStorage.setItem(key + ':calibration', JSON.stringify(c));
  return c;
}

// A clip whose sound plays: its pictures and, decoded from a copy of the bytes, its sound.
async function withSound(url, bytes) {
  const [clip, sound] = await Promise.all([Player.loadClip(bytes.slice(0), HEAD_FRAMES),
                                           Sound.decode(bytes).catch(() => null)]);
  if (!clip.timing || !sound) throw new Refused('movie ' + url + ' has no sound this browser can play');
  clip.sound = sound;
  return clip;
}

// The frames of a clip decoded before its trial may start (half a second at 30 fps): the
// rest is decoded while it plays (Player.more), so that the gap between trials is the
// decoding of these alone, however busy the machine.
const HEAD_FRAMES = 15;

// The clips of a planned trial, downloaded and their first frames decoded: a promise of
// [left, right] and, in an XAB trial, the reference third; the clip whose sound plays
// (protocol audio.play) with its sound.
function loadPair(t, audio) {
  if (t.clips) {  // a MUSHRA trial: the reference, then the hidden clips, sharing the trial's budget
    const urls = [t.reference, ...t.clips], budget = Player.TRIAL_BUDGET_BYTES / urls.length;
    return { trial: t.trial, left: t.reference, right: t.clips.join(' '), reference: null,
             clips: Promise.all(urls.map((u) => download(u).then((b) => Player.loadClip(b, HEAD_FRAMES, budget)))) };
  }
  const urls = [t.left, t.right, t.reference].filter((u) => u);  // a rating trial: one or two
  const heard = soundClip(audio, t);
  return { trial: t.trial, left: t.left, right: t.right, reference: t.reference,
           clips: Promise.all(urls.map((u) => download(u).then((b) => (u === heard ? withSound(u, b)
                                                                       : Player.loadClip(b, HEAD_FRAMES))))) };
}

// The player's sound hook for a trial of `clips` (the one with .sound plays), or null.
async function trialSound(s, clips) {
  const clip = Object.values(clips).find((c) => c && c.sound);
  if (!clip) return null;
  return Sound.trialSound(clip.sound, audioStartS(clip.timing), s.proto.audio.volume_db || 0, s.periodMs,
                          soundRate(s.proto, s.periodMs, s.hold));
}

// A loaded pair kept for showing again.
function kept(t, clips) {
  if (t.clips) return { trial: t.trial, left: t.reference, right: t.clips.join(' '), reference: null, clips: Promise.resolve(clips) };
  return { trial: t.trial, left: t.left, right: t.right, reference: t.reference, clips: Promise.resolve(clips) };
}

// A pair shown again from its first frame: as it is loaded, or, for clips decoded as
// rings (whose first frames are gone), loaded again.
function keptOrReloaded(t, clips, audio) {
  if (Player.replayable(clips)) return kept(t, clips);
  drop(kept(t, clips));
  return loadPair(t, audio);
}

// A rating trial (ITU-T P.910): for DCR the reference (the plan's `right`) once, then the
// rated clip once (to its end unless the design lets Enter cut it short), then the rating
// screen, whose "Play again" shows them again. Returns the body's ratings, plays and
// watched, with the timing of the plays summed (the last one's intervals).
async function rateTrial(s, canvas, left, reference, layout, reload) {
  const questions = s.proto.design.questions;
  const keys = s.proto.design.play_through ? {} : { Enter: 'cut' };
  const timing = { refreshes_shown: 0, refreshes_dropped: 0, interval_ms_max: 0, work_ms_median: 0 };
  let plays = 0, watched = 0, previous = null, offsetMs = null;
  for (;;) {
    for (const clip of reference ? [reference, left] : [left]) {
      canvas.hidden = false;
      document.getElementById('screen').hidden = true;
      state.phase = 'trial';
      const sound = clip === left ? await trialSound(s, { left }) : null;  // the rated clip's, if it plays
      const r = await Player.play(canvas, { left: clip }, { hold: s.hold, periodMs: s.periodMs, keys, stats: state.stats,
        layout, once: true, prompts: [''], photodiode: s.proto.photodiode, background: document.body.style.background,
        sound });
      if (sound && offsetMs === null) {  // the first play's, as a trial of pairs stores its one
        offsetMs = sound.result.offset_ms;
        state.audioOffsets.push({ trial: s.step.trial, ...sound.result });
      }
      timing.refreshes_shown += r.refreshes_shown;
      timing.refreshes_dropped += r.refreshes_dropped;
      timing.interval_ms_max = Math.max(timing.interval_ms_max, r.interval_ms_max);
      timing.work_ms_median = r.work_ms_median;
      if (clip === left) watched = Math.max(watched, r.watched);
    }
    plays += 1;
    state.phase = 'rating';
    const out = await rateScreen(questions, previous);
    if (!out.again) return { ratings: out.ratings, plays, watched, timing, offsetMs };
    previous = out.previous;
    if (!Player.replayable([left, reference].filter((c) => c))) {  // a ring's first frames are gone
      [left, reference] = await reload();
      state.clips = { left, right: reference };
    }
  }
}

// Whether `q` holds the clips of planned trial `t`.
function holds(q, t) {
  if (t.clips) return !!q && q.left === t.reference && q.right === t.clips.join(' ');
  return !!q && q.left === t.left && q.right === t.right && q.reference === t.reference;
}

// Frees a loaded (or loading) pair's bitmaps.
function drop(pair) {
  if (pair) pair.clips.then((clips) => { for (const c of clips) Player.release(c); }, () => {});
}

// The trials as the server steps through them: a block break (its text, then the step the
// server names after it) or a trial (Escape: its pause, then the trial again or the stop
// the server names), until its step is the end text, the questionnaire or done. The next
// pair downloads and decodes while the participant watches and answers this one.
async function runTrials(s) {
  const canvas = document.getElementById('pair');
  const keys = { [domKey(s.proto.key_left)]: 'left', [domKey(s.proto.key_right)]: 'right', Escape: 'escape' };
  let prefetch = null, lastKeyMs = null;
  while (inTrials(s.step)) {
    if (s.step.kind === 'break') {
      state.phase = 'break';
      await Screens.ask(s.step.text);
      s.step = s.step.then;
      lastKeyMs = null;  // a break's wait is not a gap between pairs
    }
    const t = s.plan[s.step.trial - 1];
    state.phase = 'loading';
    Screens.show('Loading…');
    const loadStart = performance.now();
    const progress = document.getElementById('progress');
    progress.textContent = progressText(t.trial, s.plan, state.trialMs);
    progress.hidden = false;
    let pair = prefetch;
    if (!holds(prefetch, t)) { drop(prefetch); pair = loadPair(t, s.proto.audio); }
    let loaded = await pair.clips;  // a rating trial's "Play again" may load a ring's clips anew
    const [left, right, reference] = loaded;
    state.loadMs.push(performance.now() - loadStart);  // what was left of download + demux + decode
    const loop = Math.min(...loaded.map((c) => c.count));  // the trial loops at its shortest clip
    const mushra = s.proto.design.kind === 'mushra';  // every clip at once, looping, then rated together
    for (const clip of loaded)  // the rest of its frames, as it plays (a rating trial's clips one after another)
      Player.more(clip, isRatingDesign(s.proto.design) && !mushra ? clip.count : loop);
    const after = s.plan[t.trial];  // the next planned trial, loading while this one plays
    prefetch = after ? loadPair(after, s.proto.audio) : null;
    const layout = trialLayout(s.proto.design, left.width, left.height);
    sizeCanvas(canvas, layout, left.width, s.proto, s.calib);
    document.getElementById('screen').hidden = true;
    canvas.hidden = false;
    state.phase = 'trial';
    state.trial = t.trial;
    state.clips = { left, right, reference };
    state.layout = layout;
    let focusLost = 0, away = false;  // losses of focus or visibility, counted once each
    const lost = () => {
      const now = document.visibilityState === 'hidden' || !document.hasFocus();
      if (now && !away) focusLost += 1;
      away = now;
    };
    window.addEventListener('blur', lost);
    window.addEventListener('focus', lost);
    document.addEventListener('visibilitychange', lost);
    const rating = isRatingDesign(s.proto.design);  // one clip (DCR: after the reference), then its rating
    const sound = rating ? null : await trialSound(s, state.clips);
    const reloadPair = async () => { drop(kept(t, loaded)); loaded = await loadPair(t, s.proto.audio).clips;
                                     for (const c of loaded) Player.more(c, c.count); return loaded; };
    if (mushra) state.clips = { tiles: loaded };
    const r = mushra ? await mushraTrial(canvas, left, loaded.slice(1), { periodMs: s.periodMs, hold: s.hold,
                         questions: s.proto.design.questions, stats: state.stats, background: document.body.style.background,
                         playThrough: s.proto.design.play_through,
                         seek: Player.seek, ahead: Player.ahead })
      : rating ? await rateTrial(s, canvas, left, right, layout, reloadPair)
                     : await Player.play(canvas, state.clips, { hold: s.hold, periodMs: s.periodMs, keys, stats: state.stats, sound,
                         photodiode: s.proto.photodiode, layout, prompts: trialPrompts(s.proto.design),
                         background: document.body.style.background });
    window.removeEventListener('blur', lost);
    window.removeEventListener('focus', lost);
    document.removeEventListener('visibilitychange', lost);
    // The gap from the key that ended the trial before to this pair's first frame.
    if (lastKeyMs !== null && !rating) state.gapMs.push({ trial: t.trial, ms: r.onset_ms - lastKeyMs });
    lastKeyMs = rating ? null : r.key_ms;
    state.clips = null;
    if (r.answer === 'escape') {
      drop(prefetch);
      prefetch = keptOrReloaded(t, loaded, s.proto.audio);  // shown again
      lastKeyMs = null;
      state.phase = 'paused';
      s.step = afterPause(s.step, await Screens.ask(s.step.pause.text, null,
                                                    [{ label: 'Go on', key: 'Enter' }, { label: 'Stop', key: 'Escape' }]));
      if (s.step.kind === 'stopped') {
        drop(prefetch);
        Screens.show(s.step.text);
        state.phase = 'stopped';
        return false;
      }
      continue;
    }
    // Kept until the reply: a repeat planned at the end of a block shows this pair next.
    const shown = Player.replayable(loaded) ? kept(t, loaded) : (drop(kept(t, loaded)), null);
    const played = rating ? r.timing : r;
    const fields = { session: s.session, trial: t.trial, expression: t.expression, a_left: t.a_left,
                     refreshes_shown: played.refreshes_shown, refreshes_dropped: played.refreshes_dropped,
                     interval_ms_max: played.interval_ms_max, work_ms_median: played.work_ms_median, focus_lost: focusLost };
    const body = rating ? ratingBody({ ...fields, ...(r.offsetMs != null ? { audio_offset_ms: r.offsetMs } : {}) },
                                     r.ratings, r.plays, r.watched)
                        : trialBody({ ...fields, ...(sound ? { audio_offset_ms: sound.result.offset_ms } : {}) }, r.answers);
    if (sound) state.audioOffsets.push({ trial: t.trial, ...sound.result });
    state.underruns = (state.underruns || 0) + (r.decoder_underruns || 0);
    localStorage.setItem(s.key + ':pending', JSON.stringify(body));
    state.phase = 'saving';
    const posted = performance.now();
    const reply = await api('trial', body, s.token);
    state.ackMs.push(performance.now() - posted);
    localStorage.removeItem(s.key + ':pending');
    state.acked += 1;
    state.trialMs.push(performance.now() - loadStart);
    state.answeredBy.push(rating ? ['rating'] : r.answers.map((a) => a.by));
    if (rating) (state.ratings = state.ratings || []).push({ trial: t.trial, ratings: r.ratings, plays: r.plays });
    s.plan = reply.plan;
    s.step = reply.step;
    const next = inTrials(s.step) ? s.plan[s.step.trial - 1] : null;
    if (next && holds(shown, next)) {
      drop(prefetch);
      prefetch = shown;
    } else {
      drop(shown);
    }
  }
  drop(prefetch);
  document.getElementById('progress').hidden = true;
  return true;
}

async function main() {
  const ctx = { api, download, state };  // what the screens before the trials need
  const body = joinBody();
  if (!body.participant && !body.PROLIFIC_PID) {
    Screens.show('This link has no participant id. Please use the link you were given.');
    state.phase = 'refused';
    return;
  }
  const join = await api('join', body);
  const s = { token: join.token, proto: join.protocol, plan: join.plan, step: join.then,
              key: 'facestudy:' + join.participant };
  state.participant = join.participant;
  const bg = s.proto.background.map((x) => Math.round(x * 255));
  document.body.style.background = `rgb(${bg[0]}, ${bg[1]}, ${bg[2]})`;
  if (join.online && !((join.online.device_passed || (await deviceCheck(ctx, s, join.online))) &&
                        (await consent(ctx, s, join.online)))) return;
  state.phase = 'instructions';
  await Screens.ask(join.step.text);  // the start instructions, or "welcome back"
  if (document.documentElement.requestFullscreen)
    document.documentElement.requestFullscreen().catch(() => {});  // stored as it stands below
  s.calib = await calibrate(s.proto, s.key);
  const heard = hasSound(s.proto.audio) ? await soundSetup(state, s.proto.audio) : {};
  Screens.show('Measuring your display…');
  s.periodMs = await Player.measureRefresh();
  const hz = 1000 / s.periodMs;
  const client = { userAgent: navigator.userAgent, platform: navigator.platform || '',
                   language: navigator.language || '', screenWidth: screen.width, screenHeight: screen.height,
                   windowWidth: innerWidth, windowHeight: innerHeight, devicePixelRatio: devicePixelRatio,
                   fullscreen: !!document.fullscreenElement };
  if (s.calib.pxPerMm) client.pxPerMm = s.calib.pxPerMm;
  if (s.calib.distanceCm) client.viewingDistanceCm = s.calib.distanceCm;
  Object.assign(client, heard);
  const pairDeg = shownDegrees(s.proto, s.calib);
  // The server says how many refreshes each movie frame is held for at the measured rate.
  const started = await api('session', { refresh_hz: hz, client, pair_width_deg: pairDeg }, s.token);
  s.session = started.session;
  s.hold = started.refreshes_per_movie_frame;
  state.session = s.session;
  state.refreshHz = hz;
  const pending = JSON.parse(localStorage.getItem(s.key + ':pending') || 'null');
  if (pending) {  // answered before a reload: stored under its first session's row
    const reply = await api('trial', pending, s.token);
    localStorage.removeItem(s.key + ':pending');
    s.plan = reply.plan;
    s.step = reply.resume;  // the server's step after "welcome back", shown before this reply
  }
  if (!(await runTrials(s))) return;
  if (s.step.kind === 'end') { state.phase = 'end'; await Screens.ask(s.step.text); }
  state.phase = 'questionnaire';
  const answers = await Screens.questionnaire(s.proto.questionnaire);
  state.phase = 'finishing';
  const done = await api('finish', { session: s.session, answers }, s.token);
  localStorage.removeItem(s.key + ':calibration');
  const screenEl = document.getElementById('screen');
  screenEl.textContent = 'Thank you. Your completion code:\n';
  screenEl.append(Object.assign(document.createElement('div'), { className: 'code', textContent: done.completion_code, id: 'code' }));
  state.completionCode = done.completion_code;
  state.phase = 'done';
  if (done.completion_url) setTimeout(() => { location.href = done.completion_url; }, 3000);
}

main().catch((e) => {
  state.phase = 'refused';
  state.error = String(e.message || e);
  Screens.show(e instanceof Refused ? 'The study cannot continue: ' + e.message
                                    : 'Something went wrong: ' + e.message + '\nReload this page to continue.');
});
