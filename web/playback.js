// The animation clock: which time step of the solution is shown, playing at a speed in steps per
// second, with pause, scrub and single steps.

export class Playback {
  constructor() {
    this.time = 0;
    this.end = 0;
    this.playing = false;
    this.speed = 4;
    this.loop = true;
  }

  /** Sets the last time step (the solution's makespan); keeps the time inside. */
  setEnd(end) {
    this.end = end;
    this.time = Math.min(this.time, end);
  }

  /** Advances by `seconds` of real time when playing; wraps around at the end if looping. */
  tick(seconds) {
    if (!this.playing) return;
    this.time += seconds * this.speed;
    if (this.time > this.end) {
      if (this.loop && this.end > 0) this.time = 0;
      else {
        this.time = this.end;
        this.playing = false;
      }
    }
  }

  /** Toggles play and pause (restarting from 0 when at the end). */
  toggle() {
    if (!this.playing && this.time >= this.end) this.time = 0;
    this.playing = !this.playing;
  }

  /** Jumps `delta` whole steps, pausing. */
  step(delta) {
    this.playing = false;
    this.time = Math.max(0, Math.min(this.end, Math.round(this.time) + delta));
  }

  /** Shows time `t` (scrubber), pausing. */
  seek(t) {
    this.playing = false;
    this.time = Math.max(0, Math.min(this.end, t));
  }
}
