// The map canvas: the grid, starts and goals, agents moving smoothly along the current solution,
// the last neighborhood's old and new paths (the teaching view) and conflicts at the shown time.
// Wheel or +/- zooms, dragging pans, fit() frames the whole map.

import { vertexAt } from './packed.js';

const FREE = [246, 246, 241];
const BLOCKED = [52, 56, 64];

/** Colour of agent `i`: hues spread by the golden angle, so neighbours in index differ. */
export function agentColor(i) {
  return `hsl(${(i * 137.508) % 360} 70% 45%)`;
}

// Ease in and out between two cells, so agents start and stop gently at each step.
function ease(f) {
  return f * f * (3 - 2 * f);
}

export class MapView {
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.instance = null;
    this.background = null;
    this.paths = null;
    this.teaching = null;
    this.conflicts = [];
    this.time = 0;
    this.scale = 1;
    this.offsetX = 0;
    this.offsetY = 0;
    this.options = { starts: false, goals: true, teaching: true };
    this.colors = [];
    this.dirty = true;
    // The map, goals and starts at the current view, redrawn only when the view changes: with
    // hundreds of agents, markers are most of a frame's drawing.
    this.underlay = document.createElement('canvas');
    this.underlayKey = '';
    this.listen();
    new ResizeObserver(() => {
      this.dirty = true;
    }).observe(canvas);
  }

  /** Shows a new instance ({width, height, cells, starts, goals}); drops paths and overlays. */
  setInstance(instance) {
    this.instance = instance;
    this.paths = null;
    this.teaching = null;
    this.conflicts = [];
    this.colors = Array.from({ length: instance.agents }, (_, i) => agentColor(i));
    const image = new ImageData(instance.width, instance.height);
    for (let v = 0; v < instance.cells.length; ++v) {
      const rgb = instance.cells[v] ? FREE : BLOCKED;
      image.data.set([rgb[0], rgb[1], rgb[2], 255], v * 4);
    }
    this.background = document.createElement('canvas');
    this.background.width = instance.width;
    this.background.height = instance.height;
    this.background.getContext('2d').putImageData(image, 0, 0);
    this.underlayKey = '';
    this.fit();
  }

  /** The solution to animate (unpacked paths), or null. */
  setPaths(paths) {
    this.paths = paths;
    this.dirty = true;
  }

  /** The last neighborhood: {agents, oldPaths, newPaths (unpacked), accepted}, or null. */
  setTeaching(teaching) {
    this.teaching = teaching;
    this.dirty = true;
  }

  /** Conflicts to mark ([{vertex, time, ...}]). */
  setConflicts(conflicts) {
    this.conflicts = conflicts;
    this.dirty = true;
  }

  /** The time step shown (fractional while moving). */
  setTime(t) {
    if (t !== this.time) this.dirty = true;
    this.time = t;
  }

  /** Turns a layer (starts, goals, teaching) on or off. */
  setOption(name, on) {
    this.options[name] = on;
    this.dirty = true;
  }

  /** Scales and centres the map to fill the canvas. */
  fit() {
    if (!this.instance) return;
    const { clientWidth: w, clientHeight: h } = this.canvas;
    this.fitPending = w === 0 || h === 0;  // hidden: fit once it shows
    if (this.fitPending) return;
    this.scale = Math.max(0.05, Math.min(w / this.instance.width, h / this.instance.height) * 0.98);
    this.offsetX = (w - this.instance.width * this.scale) / 2;
    this.offsetY = (h - this.instance.height * this.scale) / 2;
    this.dirty = true;
  }

  /** Zooms by `factor` around canvas point (x, y) (the centre by default). */
  zoom(factor, x = this.canvas.clientWidth / 2, y = this.canvas.clientHeight / 2) {
    const scale = Math.min(200, Math.max(0.05, this.scale * factor));
    this.offsetX = x - ((x - this.offsetX) * scale) / this.scale;
    this.offsetY = y - ((y - this.offsetY) * scale) / this.scale;
    this.scale = scale;
    this.dirty = true;
  }

  listen() {
    const canvas = this.canvas;
    canvas.addEventListener('wheel', (event) => {
      event.preventDefault();
      const rect = canvas.getBoundingClientRect();
      this.zoom(Math.exp(-event.deltaY * 0.0015), event.clientX - rect.left, event.clientY - rect.top);
    }, { passive: false });
    let drag = null;
    canvas.addEventListener('pointerdown', (event) => {
      drag = { x: event.clientX, y: event.clientY };
      canvas.setPointerCapture(event.pointerId);
    });
    canvas.addEventListener('pointermove', (event) => {
      if (!drag) return;
      this.offsetX += event.clientX - drag.x;
      this.offsetY += event.clientY - drag.y;
      drag = { x: event.clientX, y: event.clientY };
      this.dirty = true;
    });
    canvas.addEventListener('pointerup', () => {
      drag = null;
    });
  }

  // Canvas coordinates of the centre of vertex v.
  cellCentre(v) {
    const w = this.instance.width;
    return [this.offsetX + ((v % w) + 0.5) * this.scale, this.offsetY + (Math.floor(v / w) + 0.5) * this.scale];
  }

  // Where agent i of `paths` is at fractional time t.
  position(paths, i, t) {
    const step = Math.floor(t);
    const [ax, ay] = this.cellCentre(vertexAt(paths, i, step));
    const [bx, by] = this.cellCentre(vertexAt(paths, i, step + 1));
    const f = ease(t - step);
    return [ax + (bx - ax) * f, ay + (by - ay) * f];
  }

  /** Redraws if anything changed since the last frame. */
  draw() {
    const { canvas, ctx } = this;
    const dpr = window.devicePixelRatio || 1;
    const width = canvas.clientWidth;
    const height = canvas.clientHeight;
    if (width === 0 || height === 0) return;  // hidden (another view is showing)
    if (this.fitPending) this.fit();
    if (canvas.width !== Math.round(width * dpr) || canvas.height !== Math.round(height * dpr)) {
      canvas.width = Math.round(width * dpr);
      canvas.height = Math.round(height * dpr);
      this.dirty = true;
    }
    if (!this.dirty) return;
    this.dirty = false;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    if (!this.instance) {
      ctx.fillStyle = '#e9ebee';
      ctx.fillRect(0, 0, canvas.width, canvas.height);
      return;
    }
    this.drawUnderlay(dpr);
    ctx.drawImage(this.underlay, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    const teaching = this.options.teaching ? this.teaching : null;
    if (teaching) this.drawTeachingPaths(teaching);
    if (this.paths) this.drawAgents(teaching);
    this.drawConflicts();
  }

  // Renders the map and the chosen markers into the underlay unless the view is unchanged.
  drawUnderlay(dpr) {
    const { canvas, instance, scale, underlay } = this;
    const key = [canvas.width, canvas.height, dpr, scale, this.offsetX, this.offsetY, this.options.goals, this.options.starts].join();
    if (key === this.underlayKey && this.underlayInstance === instance) return;
    this.underlayKey = key;
    this.underlayInstance = instance;
    underlay.width = canvas.width;
    underlay.height = canvas.height;
    const ctx = underlay.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = '#e9ebee';
    ctx.fillRect(0, 0, canvas.clientWidth, canvas.clientHeight);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.background, this.offsetX, this.offsetY, instance.width * scale, instance.height * scale);
    if (this.options.goals) this.drawMarkers(ctx, instance.goals, 'goal');
    if (this.options.starts) this.drawMarkers(ctx, instance.starts, 'start');
  }

  drawMarkers(ctx, vertices, kind) {
    const { scale } = this;
    const size = Math.max(1, scale * (kind === 'goal' ? 0.5 : 0.7));
    ctx.lineWidth = Math.max(1, scale * 0.12);
    for (let i = 0; i < vertices.length; ++i) {
      const [x, y] = this.cellCentre(vertices[i]);
      if (kind === 'goal') {
        ctx.fillStyle = this.colors[i];
        ctx.globalAlpha = 0.45;
        ctx.fillRect(x - size / 2, y - size / 2, size, size);
        ctx.globalAlpha = 1;
      } else {
        ctx.strokeStyle = this.colors[i];
        ctx.strokeRect(x - size / 2, y - size / 2, size, size);
      }
    }
  }

  drawPolyline(paths, k) {
    const { ctx } = this;
    const begin = paths.offsets[k];
    const end = paths.offsets[k + 1];
    ctx.beginPath();
    for (let j = begin; j < end; ++j) {
      const [x, y] = this.cellCentre(paths.vertices[j]);
      if (j === begin) ctx.moveTo(x, y);
      else ctx.lineTo(x, y);
    }
    ctx.stroke();
  }

  // New paths solid in the agents' colours, the old ones dashed on top so both stay visible where
  // they coincide. Rejected: only the kept paths, dashed in the agents' colours.
  drawTeachingPaths({ agents, oldPaths, newPaths, accepted }) {
    const { ctx, scale } = this;
    const dash = [Math.max(2, scale * 0.4), Math.max(2, scale * 0.3)];
    ctx.lineCap = 'round';
    ctx.lineJoin = 'round';
    ctx.setLineDash(accepted ? [] : dash);
    ctx.lineWidth = Math.max(2, scale * 0.26);
    for (let k = 0; k < newPaths.count; ++k) {
      ctx.strokeStyle = this.colors[agents[k]];
      this.drawPolyline(newPaths, k);
    }
    ctx.setLineDash(dash);
    ctx.lineWidth = Math.max(1.5, scale * 0.12);
    ctx.strokeStyle = 'rgba(40, 40, 40, 0.9)';
    for (let k = 0; k < oldPaths.count; ++k) this.drawPolyline(oldPaths, k);
    ctx.setLineDash([]);
  }

  drawAgents(teaching) {
    const { ctx, scale, paths } = this;
    const t = Math.max(0, this.time);
    const radius = Math.max(1, scale * 0.38);
    const round = scale >= 4;
    for (let i = 0; i < paths.count; ++i) {
      const [x, y] = this.position(paths, i, t);
      ctx.fillStyle = this.colors[i];
      if (round) {
        ctx.beginPath();
        ctx.arc(x, y, radius, 0, 2 * Math.PI);
        ctx.fill();
      } else {
        ctx.fillRect(x - radius, y - radius, 2 * radius, 2 * radius);
      }
    }
    if (!teaching) return;
    ctx.strokeStyle = '#111';
    ctx.lineWidth = Math.max(1.5, scale * 0.14);
    for (const i of teaching.agents) {
      const [x, y] = this.position(paths, i, t);
      ctx.beginPath();
      ctx.arc(x, y, radius + Math.max(1.5, scale * 0.12), 0, 2 * Math.PI);
      ctx.stroke();
    }
  }

  drawConflicts() {
    const { ctx, scale } = this;
    const step = Math.round(this.time);
    ctx.strokeStyle = '#e5091a';
    ctx.lineWidth = Math.max(2, scale * 0.15);
    for (const c of this.conflicts) {
      if (c.time !== step) continue;
      const [x, y] = this.cellCentre(c.vertex);
      const r = Math.max(4, scale * 0.7);
      ctx.beginPath();
      ctx.moveTo(x - r, y - r);
      ctx.lineTo(x + r, y + r);
      ctx.moveTo(x + r, y - r);
      ctx.lineTo(x - r, y + r);
      ctx.stroke();
    }
  }
}
