import { isMobile } from './logic.js';

// The device check, before anything else: what this browser can do, measured here and
// judged by the server (POST /api/device): WebCodecs, sound (when the study plays it), the
// window's size, the refresh rate, and how long the study's heaviest clip takes to decode
// against how long they play (its first CHECK_FRAMES frames). Returns the findings and the refresh period (ms), which the
// session goes on with.
const CHECK_FRAMES = 60;  // the frames of the heaviest clip the check decodes

export async function measureDevice({ clipUrl, download, loadClip, release, measureRefresh }) {
  const periodMs = await measureRefresh();
  const findings = {
    webcodecs: typeof VideoDecoder !== 'undefined',
    audio: typeof AudioContext !== 'undefined' || typeof webkitAudioContext !== 'undefined',
    width: Math.max(1, Math.round(innerWidth)), height: Math.max(1, Math.round(innerHeight)),
    refresh_hz: 1000 / periodMs, decode_s: -1, clip_s: 0,
    mobile: isMobile(navigator.userAgent, navigator.userAgentData, navigator.maxTouchPoints || 0),
    touch: (navigator.maxTouchPoints || 0) > 0,
  };
  if (findings.webcodecs && clipUrl) {
    try {
      const bytes = await download(clipUrl);
      const start = performance.now();
      // Its first 2 s (at 30 fps) decoded as fast as the browser can, none kept.
      const clip = await loadClip(bytes, CHECK_FRAMES, Infinity, false);
      findings.decode_s = (performance.now() - start) / 1000;
      findings.clip_s = (Math.min(clip.decoded, clip.count) * clip.duration_s) / clip.count;
      release(clip);
    } catch (e) {
      findings.decode_s = -1;
    }
  }
  return { findings, periodMs };
}
