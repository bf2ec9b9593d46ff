import { measureDevice } from './device_check.js';
import { Player } from './player.js';
import { Sound } from './sound.js';
import { Screens } from './screens.js';

// The screens before a session's trials that the server may ask for: the device check,
// consent, and sound (its unlock, volume and headphone check). Each takes what it needs of
// app.js: `api` (a request with retries), `download` (a clip's bytes) and `state` (the
// window global the browser tests read).

// The device check (device_check.js), judged by the server: false, with the reasons and
// the screen-out code on screen, for a browser it turns away.
export async function deviceCheck({ api, download, state }, s, online) {
  state.phase = 'device check';
  Screens.show('Checking that this browser can run the study…');
  const { findings } = await measureDevice({ clipUrl: online.device_clip, download, loadClip: Player.loadClip,
                                             release: Player.release, measureRefresh: Player.measureRefresh });
  state.device = findings;
  const verdict = await api('device', findings, s.token);
  state.deviceVerdict = verdict;
  if (verdict.passed) return true;
  Screens.screenedOut(verdict.reasons, verdict.screen_out_code, verdict.screen_out_url);
  state.phase = 'screened out';
  return false;
}

// The protocol's consent screen, unless given before: false when declined.
export async function consent({ api, state }, s, online) {
  if (!online.consent || online.consented) return true;
  state.phase = 'consent';
  if (await Screens.consent(online.consent)) {
    await api('consent', { accepted: true }, s.token);
    return true;
  }
  Screens.show('You chose not to take part. You will not be asked anything; you may close this page.');
  state.phase = 'declined';
  return false;
}

// Sound on (the participant's click), the volume screen and the protocol's headphone check:
// what the session's client record keeps of them.
export async function soundSetup(state, audio) {
  state.phase = 'sound';
  await Sound.unlock();
  const volumeDb = audio.volume_db || 0;
  await Sound.volumeScreen(volumeDb);
  const out = Sound.describe();
  if (audio.headphone_check === 'woods2017') {
    state.phase = 'headphone check';
    const r = await Sound.headphoneCheck(volumeDb);
    Object.assign(out, { headphoneCheck: 'woods2017', headphoneCorrect: r.correct, headphoneTrials: r.trials,
                         headphonePassed: r.passed });
    state.headphone = r;
  }
  return out;
}
