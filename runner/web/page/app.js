'use strict';
// The participant's session: join, instructions, calibration, the trials in lockstep,
// block breaks, the questionnaire, the completion code. Each answered trial is kept in
// localStorage and POSTed with its trial number as the idempotency key, retried with
// backoff until the server acknowledges it; the next trial starts only then, so a reload,
// a lost connection or a server restart resumes at the first unanswered trial.
const state = { phase: 'loading', trial: 0, acked: 0, stats: { drawn: 0, lastK: -1 }, loadMs: [] };
window.facestudy = state;  // read by the browser tests

const KEY_NAMES = { LEFT: 'ArrowLeft', RIGHT: 'ArrowRight', UP: 'ArrowUp', DOWN: 'ArrowDown',
                    SPACE: ' ', ENTER: 'Enter' };
const domKey = (name) => KEY_NAMES[name] || name.toUpperCase();
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

class Refused extends Error {}

// One API request: retried on network errors, 5xx and 429 with exponential backoff;
// another 4xx is final (Refused, with the server's line).
async function api(name, body, token) {
  const status = document.getElementById('status');
  for (let attempt = 0, wait = 250; ; ++attempt, wait = Math.min(8000, wait * 2)) {
    let res = null;
    try {
      const headers = { 'Content-Type': 'application/json' };
      if (token) headers.Authorization = 'Bearer ' + token;
      res = await fetch('/api/' + name, { method: 'POST', headers, body: JSON.stringify(body),
                                          cache: 'no-store' });
    } catch (e) { res = null; }
    if (res && res.ok) { status.hidden = true; return res.json(); }
    if (res && res.status >= 400 && res.status < 500 && res.status !== 429 && res.status !== 408)
      throw new Refused((await res.text()).trim());
    status.hidden = false;
    status.textContent = 'Connection to the study lost: retrying… (nothing is lost)';
    state.retries = (state.retries || 0) + 1;
    await sleep(wait);
  }
}

async function download(url) {
  for (let wait = 250; ; wait = Math.min(8000, wait * 2)) {
    try {
      const res = await fetch(url, { cache: 'force-cache' });
      if (res.ok) return res.arrayBuffer();
      if (res.status === 404) throw new Refused('movie ' + url + ' is not on the server');
    } catch (e) { if (e instanceof Refused) throw e; }
    await sleep(wait);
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

// The pair's width in degrees when the calibration gives its size on screen, else 0.
function shownDegrees(proto, calib) {
  return proto.pair_width_deg > 0 && calib.pxPerMm && calib.distanceCm ? proto.pair_width_deg : 0;
}

function sizeCanvas(canvas, clipW, clipH, proto, calib) {
  const aspect = (2 * clipW) / clipH;
  let width = Math.min(window.innerWidth * 0.96, window.innerHeight * 0.9 * aspect);
  const deg = shownDegrees(proto, calib);
  if (deg > 0) width = 2 * calib.distanceCm * 10 * Math.tan((deg * Math.PI) / 360) * calib.pxPerMm;
  canvas.style.width = width + 'px';
  canvas.style.height = width / aspect + 'px';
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

async function runTrials(s) {
  const canvas = document.getElementById('pair');
  const keys = { [domKey(s.proto.key_left)]: 'left', [domKey(s.proto.key_right)]: 'right', Escape: 'escape' };
  const first = s.next;
  let prefetch = null;
  while (s.next <= s.plan.length) {
    const t = s.plan[s.next - 1];
    if (s.next > first && t.block !== s.plan[s.next - 2].block) {
      state.phase = 'break';
      await Screens.ask(s.proto.instructions_block_break || 'Break. Press any key.');
    }
    state.phase = 'loading';
    Screens.show('Loading…');
    const loadStart = performance.now();
    const bytes = prefetch && prefetch.trial === t.trial && prefetch.left === t.left ? prefetch
      : { left: t.left, right: t.right, a: download(t.left), b: download(t.right) };
    const [left, right] = await Promise.all([bytes.a.then(Player.loadClip), bytes.b.then(Player.loadClip)]);
    const after = s.plan[s.next];  // downloads of the next trial while this one plays
    prefetch = after ? { trial: after.trial, left: after.left, a: download(after.left), b: download(after.right) } : null;
    state.loadMs.push(performance.now() - loadStart);  // download wait + demux + decode
    sizeCanvas(canvas, left.width, left.height, s.proto, s.calib);
    document.getElementById('screen').hidden = true;
    canvas.hidden = false;
    state.phase = 'trial';
    state.trial = t.trial;
    state.clips = { left, right };
    let focusLost = 0, away = false;  // losses of focus or visibility, counted once each
    const lost = () => {
      const now = document.visibilityState === 'hidden' || !document.hasFocus();
      if (now && !away) focusLost += 1;
      away = now;
    };
    window.addEventListener('blur', lost);
    window.addEventListener('focus', lost);
    document.addEventListener('visibilitychange', lost);
    const r = await Player.play(canvas, left, right, { hold: s.hold, periodMs: s.periodMs, keys, stats: state.stats,
      photodiode: s.proto.photodiode });
    window.removeEventListener('blur', lost);
    window.removeEventListener('focus', lost);
    document.removeEventListener('visibilitychange', lost);
    state.clips = null;
    Player.release(left);
    Player.release(right);
    if (r.answer === 'escape') {
      state.phase = 'paused';
      const k = await Screens.ask('Paused. Press Escape again to stop (everything so far is saved), any other key to repeat this trial.');
      if (k === 'Escape') { Screens.show('Stopped. Open this link again to continue where you left off.'); state.phase = 'stopped'; return false; }
      continue;
    }
    const body = { session: s.session, trial: t.trial, expression: t.expression, a_left: t.a_left,
                   response: r.answer, rt_s: r.rt_s, refreshes_shown: r.refreshes_shown,
                   refreshes_dropped: r.refreshes_dropped, interval_ms_max: r.interval_ms_max,
                   work_ms_median: r.work_ms_median, focus_lost: focusLost };
    localStorage.setItem(s.key + ':pending', JSON.stringify(body));
    state.phase = 'saving';
    const reply = await api('trial', body, s.token);
    localStorage.removeItem(s.key + ':pending');
    state.acked += 1;
    s.plan = reply.plan;
    s.next = reply.next;
  }
  return true;
}

async function main() {
  const body = joinBody();
  if (!body.participant && !body.PROLIFIC_PID) {
    Screens.show('This link has no participant id. Please use the link you were given.');
    state.phase = 'refused';
    return;
  }
  const join = await api('join', body);
  const s = { token: join.token, proto: join.protocol, plan: join.plan, next: join.next,
              key: 'facestudy:' + join.participant };
  state.participant = join.participant;
  const bg = s.proto.background.map((x) => Math.round(x * 255));
  document.body.style.background = `rgb(${bg[0]}, ${bg[1]}, ${bg[2]})`;
  state.phase = 'instructions';
  await Screens.ask(s.next === 1 ? s.proto.instructions_start : 'Welcome back. Press any key to continue.');
  if (document.documentElement.requestFullscreen)
    document.documentElement.requestFullscreen().catch(() => {});  // stored as it stands below
  s.calib = await calibrate(s.proto, s.key);
  Screens.show('Measuring your display…');
  s.periodMs = await Player.measureRefresh();
  const hz = 1000 / s.periodMs;
  s.hold = Math.max(1, Math.round(hz / s.proto.movie_fps));
  const client = { userAgent: navigator.userAgent, platform: navigator.platform || '',
                   language: navigator.language || '', screenWidth: screen.width, screenHeight: screen.height,
                   windowWidth: innerWidth, windowHeight: innerHeight, devicePixelRatio: devicePixelRatio,
                   refreshesPerMovieFrame: s.hold, movieFpsShown: hz / s.hold,
                   fullscreen: !!document.fullscreenElement };
  if (s.calib.pxPerMm) client.pxPerMm = s.calib.pxPerMm;
  if (s.calib.distanceCm) client.viewingDistanceCm = s.calib.distanceCm;
  const pairDeg = shownDegrees(s.proto, s.calib);
  s.session = (await api('session', { refresh_hz: hz, client, pair_width_deg: pairDeg }, s.token)).session;
  state.session = s.session;
  state.refreshHz = hz;
  const pending = JSON.parse(localStorage.getItem(s.key + ':pending') || 'null');
  if (pending) {  // answered before a reload: stored under its first session's row
    const reply = await api('trial', pending, s.token);
    localStorage.removeItem(s.key + ':pending');
    s.plan = reply.plan;
    s.next = reply.next;
  }
  if (!(await runTrials(s))) return;
  if (s.proto.instructions_end) { state.phase = 'end'; await Screens.ask(s.proto.instructions_end); }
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
