// The decoder: a whole MP4 (already downloaded) is demuxed by mp4box.js and its H.264
// samples decoded by WebCodecs' VideoDecoder into ImageBitmaps, in a worker of its own,
// so that loading the next pair while a trial plays leaves the page's main thread (and
// its requestAnimationFrame) alone. A message {id, buffer, want} starts a clip (below);
// the frames come back one by one as they are decoded (the bitmaps transferred). timing:
// what audio_sync.js audioStartS needs to place the clip's sound against its frame 0
// ({movieTimescale, video: {timescale, edits, minCts}, audio: {timescale, edits}}), or
// null for a movie without an audio track.
importScripts('/static/mp4box.all.min.js');

function demux(buffer) {
  const file = MP4Box.createFile();
  let track = null, failure = null;
  const samples = [];
  file.onError = (e) => { failure = e; };
  file.onReady = (info) => {
    track = info.videoTracks[0] || null;
    if (!track) return;
    file.setExtractionOptions(track.id, null, { nbSamples: 1e7 });
    file.start();
  };
  file.onSamples = (id, user, s) => { for (const x of s) samples.push(x); };
  buffer.fileStart = 0;
  file.appendBuffer(buffer);
  file.flush();
  if (failure || !track) throw new Error('not an MP4 with a video track');
  let description = null;
  for (const entry of file.getTrackById(track.id).mdia.minf.stbl.stsd.entries) {
    if (!entry.avcC) continue;
    const s = new DataStream(undefined, 0, DataStream.BIG_ENDIAN);
    entry.avcC.write(s);
    description = new Uint8Array(s.buffer, 8);  // the avcC box without its header
  }
  if (!description) throw new Error('not H.264 (no avcC box)');
  return { codec: track.codec, width: track.video.width, height: track.video.height,
           description, samples, timing: trackTiming(file, track, samples) };
}

// The edit lists and timescales of the video track and the first audio track (or null).
function trackTiming(file, video, samples) {
  const audio = file.getInfo().audioTracks[0];
  if (!audio) return null;
  const edits = (id) => {
    const trak = file.getTrackById(id);
    const elst = trak.edts && trak.edts.elst;
    return elst ? elst.entries.map((e) => ({ segment_duration: e.segment_duration, media_time: e.media_time })) : [];
  };
  let minCts = Infinity;
  for (const s of samples) minCts = Math.min(minCts, s.cts);
  return { movieTimescale: file.moov.mvhd.timescale,
           video: { timescale: video.timescale, edits: edits(video.id), minCts: samples.length ? minCts : 0 },
           audio: { timescale: audio.timescale, edits: edits(audio.id) } };
}

// A clip being decoded: its samples are fed to the decoder up to frame `want` (and a few
// more, for the decoder's reordering), each frame posted as soon as it is a bitmap:
// {id, index, cycle, frame}; the first message {id, meta: {width, height, count, timing,
// duration_s, ring}}, and, for a clip decoded once, the last {id, done: true}. {id, want}
// asks for more frames (Infinity: all); {id, cancel: true} stops and closes the decoder. A
// frame's index is its place in presentation order (by timestamp).
//
// A clip whose frames would take more than `budget` bytes as bitmaps is decoded as a ring
// instead (meta.ring true): never more than RING_FRAMES ahead of the frame the page last
// showed ({id, playhead: m}, movie frames since the trial's first, counting loops), and
// again from its first frame after its last (cycle + 1), for as long as it plays; {id,
// loop: n} makes a ring loop after its first n frames (the trial's shortest clip).
//
// {id, seek: f, cycle: c} (a MUSHRA trial's scrubber) starts a ring again at its key frame
// at or before frame f, as loop c: the frames before f are decoded but never posted.
const REORDER_SLACK = 16;  // frames fed beyond the ones wanted (x264 reorders fewer)
const RING_FRAMES = 8;     // a ring's frames decoded ahead of the one shown: 0.27 s at 30 fps
const jobs = new Map();

// A sample's time in whole microseconds, as a chunk's and a frame's timestamps hold it.
const micros = (t, timescale) => Math.trunc((t * 1e6) / timescale);

// Whether the job may feed its decoder one more sample now: its outputs (counting loops)
// short of the frames wanted (a ring's: RING_FRAMES past the playhead), and fewer than
// REORDER_SLACK samples inside the decoder. So a clip holds about the frames wanted as
// bitmaps, however far ahead its samples could be fed.
function mayFeed(job) {
  const wanted = job.ring ? Math.min(job.want, Math.max(job.head, job.playhead + RING_FRAMES)) : job.want;
  return job.fed < job.samples.length && job.fed - job.out < REORDER_SLACK &&
         job.cycle * job.loop + job.base + job.seen < wanted;
}

// A ring's loop ends once every frame of it (presentation index below `loop`) is out: the
// samples fed beyond it, for the decoder's reordering, only make frames the page drops.
function loopDone(job) {
  return job.ring ? job.base + job.seen >= job.loop : job.fed === job.samples.length;
}

// A ring from its key frame at or before presentation frame f, as loop `cycle`.
function seek(job, f, cycle) {
  let from = 0;
  for (let d = 0; d < job.samples.length; ++d)
    if (job.samples[d].is_sync && job.present[d] <= f) from = d;
  job.decoder.reset();
  job.decoder.configure(job.config);
  job.cycle = cycle, job.fed = from, job.out = from, job.seen = 0, job.pending = [], job.flushing = false;
  job.base = job.present[from], job.skipBelow = f, job.playhead = cycle * job.loop + f;
  job.epoch += 1;  // outputs of the decoding before are dropped
  pump(job);
}

function pump(job) {
  while (!job.closed && !job.flushing && mayFeed(job)) {
    const s = job.samples[job.fed++];
    job.decoder.decode(new EncodedVideoChunk({
      type: s.is_sync ? 'key' : 'delta', timestamp: micros(s.cts, s.timescale),
      duration: micros(s.duration, s.timescale), data: s.data }));
  }
  if (!job.closed && !job.flushing && (loopDone(job) || job.fed === job.samples.length)) {
    job.flushing = true;
    const epoch = job.epoch;  // a seek resets the decoder: this flush's end is then moot
    job.decoder.flush().then(() => Promise.all(job.pending)).then(() => {
      if (job.closed || epoch !== job.epoch) return;
      if (!job.ring) {
        postMessage({ id: job.id, done: true });
        finish(job);
        return;
      }
      job.decoder.reset();  // the next loop: from the first (key) frame again
      job.decoder.configure(job.config);
      job.cycle += 1, job.fed = 0, job.out = 0, job.seen = 0, job.pending = [], job.flushing = false;
      job.base = 0, job.skipBelow = 0;
      pump(job);
    }, (e) => { if (epoch === job.epoch) fail(job, e); });
  }
}

function finish(job) {
  job.closed = true;
  jobs.delete(job.id);
  if (job.decoder.state !== 'closed') job.decoder.close();
}

function fail(job, e) {
  if (job.closed) return;
  postMessage({ id: job.id, error: String((e && e.message) || e) });
  finish(job);
}

async function start(id, buffer, want, budget) {
  const clip = demux(buffer);
  const config = { codec: clip.codec, codedWidth: clip.width, codedHeight: clip.height,
                   description: clip.description, optimizeForLatency: false };
  const support = await VideoDecoder.isConfigSupported(config);
  if (!support.supported) throw new Error('this browser cannot decode ' + clip.codec);
  const order = clip.samples.map((s) => micros(s.cts, s.timescale)).sort((a, b) => a - b);
  // A ring only for a clip longer than the frames it keeps ahead: a shorter one would
  // be decoded a whole loop ahead of the frame shown.
  const ring = clip.samples.length * clip.width * clip.height * 4 > budget &&
               clip.samples.length > 2 * (RING_FRAMES + REORDER_SLACK);
  const job = { id, samples: clip.samples, config, fed: 0, want, pending: [], closed: false,
                flushing: false, decoder: null, ring, cycle: 0, playhead: 0, loop: clip.samples.length, out: 0,
                seen: 0, head: want, base: 0, skipBelow: 0, epoch: 0,
                present: clip.samples.map((s) => order.indexOf(micros(s.cts, s.timescale))) };
  job.decoder = new VideoDecoder({
    output: (frame) => {
      const index = order.indexOf(frame.timestamp), cycle = job.cycle, epoch = job.epoch;
      job.out += 1;
      if (index < job.loop && index >= job.base) job.seen += 1;
      if (index < job.skipBelow) { frame.close(); pump(job); return; }  // before a seek's frame
      job.pending.push(createImageBitmap(frame).then((b) => {
        if (job.closed || epoch !== job.epoch) { b.close(); return; }
        postMessage({ id, index, cycle, frame: b }, [b]);
      }).finally(() => frame.close()));
      pump(job);
    },
    error: (e) => fail(job, e),
  });
  job.decoder.configure(config);
  jobs.set(id, job);
  const durationS = clip.samples.reduce((sum, s) => sum + s.duration / s.timescale, 0);
  postMessage({ id, meta: { width: clip.width, height: clip.height, count: clip.samples.length,
                            timing: clip.timing, duration_s: durationS, ring } });
  pump(job);
}

onmessage = async (e) => {
  const { id } = e.data;
  const job = jobs.get(id);
  if (e.data.cancel) { if (job) finish(job); return; }
  if (!e.data.buffer) {  // more frames wanted, or the page's playhead moved on
    if (!job) return;
    if (e.data.seek !== undefined) { if (job.ring) seek(job, e.data.seek, e.data.cycle || 0); return; }
    if (e.data.want !== undefined) job.want = Math.max(job.want, e.data.want);
    if (e.data.playhead !== undefined) job.playhead = Math.max(job.playhead, e.data.playhead);
    if (e.data.loop !== undefined && job.ring)  // the trial loops at its shortest clip
      job.loop = Math.min(job.samples.length, e.data.loop);
    pump(job);
    return;
  }
  try {
    await start(id, e.data.buffer, e.data.want === undefined ? Infinity : e.data.want,
                e.data.budget === undefined ? Infinity : e.data.budget);
  } catch (err) {
    postMessage({ id, error: String((err && err.message) || err) });
  }
};
