// The time model of the editor: THE playhead, playback, the preview range and the markers.
//
// Every view reads time from here and is told of changes here (the graph, the dope sheet, the
// channel list, the 3-D preview). The one instance is `app.timeline` (also
// `window.mcEditor.timeline`). For another view:
//
//   const tl = app.timeline;
//   tl.frame          the playhead in frames (a whole frame while playing; fractional when
//                     scrubbed with snapping off)
//   tl.time           the playhead in the clip's time unit: what Channel.evaluate(t) takes
//   tl.playing        0 when stopped, else the speed in clip frames per real frame time
//                     (1 forward, -1 backward, 2 / 4 / -2 ... after repeated L / J)
//   tl.fps            the clip's frames per second
//   tl.range()        [first, last] whole frames playback loops over (the preview range, or
//                     the clip's keys)
//   tl.preview        the preview range [first, last] or null
//   tl.markers        [{frame, name}] sorted by frame (saved in the file's meta.markers)
//   tl.clip           the current channels, as drawn: {names(), channel(name), value(name, t)}
//                     (channel(name) is a model.js Channel: evaluate(t), derivative(t, d),
//                     t(i) / v(i) of its keys; rotation channels are NAME.x .. NAME.w)
//   tl.dropped        frames skipped since playback started (drawing could not keep up)
//
//   const off = tl.subscribe((event, tl) => { ... });   // off() unsubscribes
//
// Events (the second argument is the timeline itself):
//   "playhead"  the playhead moved (every shown frame while playing, scrubbing, keys)
//   "play"      playback started, stopped or changed speed
//   "range"     the preview range changed
//   "markers"   the markers changed
//   "clip"      channels changed: an edit, undo or redo, another tab's edit, a document load,
//               or a drag in progress (coalesced to at most one event per animation frame);
//               tl.changed is the set of scalar channel names concerned (null: all)
//
// Playback runs in real time against the page clock (performance.now): the frame shown is
// first + floor(elapsed * fps * speed) wrapped into the range, so when drawing lags frames are
// dropped (counted in tl.dropped), never slowed down.

export class Timeline {
  constructor(app) {
    this.app = app;
    this.frame = 0;
    this.playing = 0;
    this.preview = null;
    this.markers = [];
    this.dropped = 0;
    this.shown = 0;        // frames shown since playback started
    this.shownAt = [];     // clock times of the last frames shown (the display rate)
    this.changed = null;
    this.listeners = new Set();
    this._raf = 0;
    this._clipRaf = 0;
    this._pending = null;
    this._start = null;    // {now, frame, lastIndex}: the clock's origin of the current playback
    this._startFrame = 0;  // where playback started (Esc returns there)
    const tl = this;
    this.clip = {
      names: () => app.order.slice(),
      channel: (name) => app.channel(name),
      value: (name, t) => { const ch = app.channel(name); return ch ? ch.evaluate(t) : NaN; },
      get fps() { return tl.fps; },
      get fpu() { return app.fpu; },
    };
  }

  get fps() { return this.app.fps; }
  get time() { return this.frame / this.app.fpu; }

  subscribe(fn) {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }
  emit(event) {
    for (const fn of [...this.listeners]) {
      try { fn(event, this); } catch (e) { console.error(e); }
    }
  }

  // -- the playhead -----------------------------------------------------------------------------
  setFrame(f, { fromPlayback = false } = {}) {
    if (!Number.isFinite(f)) return;
    if (this.playing && !fromPlayback) {
      // moving the playhead while playing restarts the clock from there
      this._setStart(performance.now(), Math.round(f));
    }
    this.frame = f;
    this.emit("playhead");
  }

  // the frames playback loops over: the preview range, or the clip's keys (whole frames)
  range() {
    if (this.preview) return this.preview.slice();
    const r = this.app.keyRange();
    if (!r) return [0, 100];
    const a = Math.floor(r[0] + 1e-9), b = Math.ceil(r[1] - 1e-9);
    return [a, Math.max(b, a)];
  }

  setPreview(a, b) {
    if (a === null || a === undefined) this.preview = null;
    else {
      let lo = Math.round(Math.min(a, b)), hi = Math.round(Math.max(a, b));
      if (hi === lo) hi = lo + 1;
      this.preview = [lo, hi];
    }
    if (this.playing) this._restartClock();
    this.emit("range");
  }

  // -- playback -----------------------------------------------------------------------------------
  play(speed = 1) {
    if (!Number.isFinite(speed) || speed === 0) { this.stop(); return; }
    const wasPlaying = this.playing;
    this.playing = speed;
    if (!wasPlaying) {
      this._startFrame = this.frame;
      this.dropped = 0;
      this.shown = 0;
      this.shownAt = [];
      const [a, b] = this.range();
      // outside the range, playback starts at its beginning (or its end, backwards)
      let f = Math.round(this.frame);
      if (f < a || f > b) f = speed > 0 ? a : b;
      const now = performance.now();
      this._setStart(now, f);
      this.clock = now;
      this.setFrame(f, { fromPlayback: true });
    } else this._restartClock();
    this.emit("play");
    if (!this._raf) this._raf = requestAnimationFrame((now) => this._tick(now));
  }

  stop({ restore = false } = {}) {
    if (!this.playing) return;
    this.playing = 0;
    cancelAnimationFrame(this._raf);
    this._raf = 0;
    this._start = null;
    if (restore) this.setFrame(this._startFrame);
    this.emit("play");
  }

  // frames shown per second over the last second of playback (the clip's fps when it keeps up)
  displayRate(now = performance.now()) {
    const ts = this.shownAt.filter((t) => t > now - 1000);
    if (ts.length < 2) return null;
    return (ts.length - 1) / ((ts[ts.length - 1] - ts[0]) / 1000);
  }

  toggle() { if (this.playing) this.stop(); else this.play(1); }

  // J / L as in video tools: play backwards / forwards, faster on each press; K stops
  shuttle(dir) {
    if (this.playing && Math.sign(this.playing) === dir) this.play(Math.max(-8, Math.min(8, this.playing * 2)));
    else this.play(dir);
  }

  // the clock's origin: frame `frame` is shown at time `now`; lastStart (for tests) keeps it
  _setStart(now, frame) {
    this._start = { now, frame, lastIndex: 0 };
    this.lastStart = { now, frame };
  }

  _restartClock() {
    this._setStart(performance.now(), Math.round(this.frame));
  }

  // The frame at clock time `now`: index k = floor(elapsed * fps * |speed|) steps from the start
  // frame, wrapped into the range (looping).
  frameAt(now) {
    const s = this._start;
    const [a, b] = this.range();
    const n = b - a + 1;
    const steps = Math.floor(Math.max(0, now - s.now) / 1000 * this.fps * Math.abs(this.playing) + 1e-9);
    const dir = Math.sign(this.playing);
    const pos = ((Math.min(Math.max(s.frame, a), b) - a + dir * steps) % n + n) % n;
    return { frame: a + pos, steps };
  }

  _tick(now) {
    this._raf = 0;
    if (!this.playing) return;
    // requestAnimationFrame's timestamp is the frame's start; the clock is performance.now()
    const t = Math.max(now, this._start.now);
    const { frame, steps } = this.frameAt(t);
    if (steps !== this._start.lastIndex) {
      this.dropped += Math.max(0, steps - this._start.lastIndex - 1);
      this._start.lastIndex = steps;
      this.shown++;
      this.shownAt.push(t);
      this.clock = t;  // the clock time this frame was chosen for
      if (this.shownAt.length > 240) this.shownAt.splice(0, this.shownAt.length - 240);
      this.setFrame(frame, { fromPlayback: true });
    }
    this._raf = requestAnimationFrame((n) => this._tick(n));
  }

  // -- markers (the file's meta.markers: [{frame, name}]) -----------------------------------------
  setMarkers(list) {
    const ms = Array.isArray(list) ? list.filter((m) => m && Number.isFinite(m.frame))
      .map((m) => ({ frame: m.frame, name: String(m.name ?? "") })) : [];
    ms.sort((p, q) => p.frame - q.frame);
    const same = ms.length === this.markers.length && ms.every((m, i) => m.frame === this.markers[i].frame && m.name === this.markers[i].name);
    this.markers = ms;
    if (!same) this.emit("markers");
  }
  markerAt(frame) { return this.markers.find((m) => m.frame === frame) || null; }

  // -- channels changed ---------------------------------------------------------------------------
  // names: scalar channel names, or null for every channel
  clipChanged(names = null) {
    if (!this._clipRaf) {
      this._pending = names === null ? null : new Set(names);
      this._clipRaf = requestAnimationFrame(() => {
        this._clipRaf = 0;
        this.changed = this._pending;
        this._pending = null;
        this.emit("clip");
      });
    } else if (names === null) this._pending = null;
    else if (this._pending) for (const n of names) this._pending.add(n);
  }
}
