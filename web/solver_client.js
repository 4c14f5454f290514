// The page's handle on one solver worker: promise-returning requests, and callbacks for the
// progress the worker posts while it runs. Solve and Compare each use their own.

export class SolverClient {
  /** A new worker; `onProgress(message)`, `onFinished(message)`, `onError(text)` get its news. */
  constructor({ onProgress = () => {}, onFinished = () => {}, onError = () => {} } = {}) {
    this.onProgress = onProgress;
    this.onFinished = onFinished;
    this.onError = onError;
    this.pending = new Map();
    this.nextId = 1;
    this.worker = new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
    this.worker.onmessage = ({ data }) => this.receive(data);
    this.worker.onerror = (event) => {
      event.preventDefault();
      this.fail(`the solver worker failed: ${event.message || 'could not load lnslab.mjs / lnslab.wasm'}`);
    };
    this.worker.onmessageerror = () => this.fail('the solver worker sent an unreadable message');
  }

  receive(data) {
    if (data.type === 'reply') {
      const resolve = this.pending.get(data.id);
      this.pending.delete(data.id);
      if (resolve) resolve(data);
    } else if (data.type === 'progress') {
      this.onProgress(data);
    } else if (data.type === 'finished') {
      this.onFinished(data);
    } else if (data.type === 'error') {
      this.onError(data.message);
    }
  }

  // Settles every waiting request with the failure, so no caller hangs.
  fail(message) {
    for (const resolve of this.pending.values()) resolve({ ok: false, message });
    this.pending.clear();
    this.onError(message);
  }

  /** Sends request `type` with `fields`; resolves to the worker's reply {ok, message, ...}. */
  request(type, fields = {}) {
    if (!this.worker) return Promise.resolve({ ok: false, message: 'the solver was stopped' });
    const id = this.nextId++;
    return new Promise((resolve) => {
      this.pending.set(id, resolve);
      this.worker.postMessage({ ...fields, id, type });
    });
  }

  /** Stops the worker at once (even inside a long initial solve); pending requests fail. */
  terminate() {
    if (!this.worker) return;
    this.worker.terminate();
    this.worker = null;
    for (const resolve of this.pending.values()) resolve({ ok: false, message: 'the solver was stopped' });
    this.pending.clear();
  }
}
