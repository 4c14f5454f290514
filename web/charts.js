// A small canvas chart for step curves (delay holds until the next improvement), several series
// overlaid, each optionally with a shaded band (e.g. min to max over runs). Drawn on demand, at
// most once per animation frame.

const PALETTE = ['#1f6feb', '#d1242f', '#1a7f37', '#9a6700', '#8250df', '#bf3989'];

/** The colour of series `k` (shared by the compare table's legend). */
export function seriesColor(k) {
  return PALETTE[k % PALETTE.length];
}

function niceStep(range, targetTicks) {
  const raw = range / Math.max(1, targetTicks);
  const power = 10 ** Math.floor(Math.log10(raw || 1));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * power >= raw) return m * power;
  return 10 * power;
}

// A tick label with as many decimals as the tick step needs.
function formatTick(value, step) {
  if (Math.abs(value) >= 1e6) return `${(value / 1e6).toFixed(1)}M`;
  if (Math.abs(value) >= 1e4) return `${(value / 1e3).toFixed(0)}k`;
  let decimals = 0;
  while (decimals < 8 && Math.abs(step * 10 ** decimals - Math.round(step * 10 ** decimals)) > 1e-6) decimals += 1;
  return value.toFixed(decimals);
}

export class StepChart {
  /** A chart on `canvas` with axis titles; series are added with setSeries(). */
  constructor(canvas, { xLabel, yLabel }) {
    this.canvas = canvas;
    this.xLabel = xLabel;
    this.yLabel = yLabel;
    this.series = [];
    this.queued = false;
    new ResizeObserver(() => this.redraw()).observe(canvas);
  }

  /** Replaces the series: [{label, color, points: [[x, y], ...], extendTo, band}] where `extendTo`
   * carries the last value on to that x (the run goes on without improving) and `band`
   * ([[x, low, high], ...], optional) is shaded behind the line as steps too. */
  setSeries(series) {
    this.series = series;
    this.redraw();
  }

  /** Schedules a redraw on the next animation frame. */
  redraw() {
    if (this.queued) return;
    this.queued = true;
    requestAnimationFrame(() => {
      this.queued = false;
      this.draw();
    });
  }

  bounds() {
    let xMax = 0;
    let yMin = Infinity;
    let yMax = -Infinity;
    for (const s of this.series) {
      for (const [x, y] of s.points) {
        xMax = Math.max(xMax, x);
        yMin = Math.min(yMin, y);
        yMax = Math.max(yMax, y);
      }
      for (const [x, low, high] of s.band ?? []) {
        xMax = Math.max(xMax, x);
        yMin = Math.min(yMin, low);
        yMax = Math.max(yMax, high);
      }
      if (s.extendTo) xMax = Math.max(xMax, s.extendTo);
    }
    if (!Number.isFinite(yMin)) return { xMax: 1, yMin: 0, yMax: 1 };
    const pad = Math.max(1, (yMax - yMin) * 0.05);
    return { xMax: xMax || 1, yMin: Math.max(0, yMin - pad), yMax: yMax + pad };
  }

  draw() {
    const { canvas } = this;
    const dpr = window.devicePixelRatio || 1;
    const width = canvas.clientWidth;
    const height = canvas.clientHeight;
    if (width === 0 || height === 0) return;
    if (canvas.width !== Math.round(width * dpr) || canvas.height !== Math.round(height * dpr)) {
      canvas.width = Math.round(width * dpr);
      canvas.height = Math.round(height * dpr);
    }
    const ctx = canvas.getContext('2d');
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, width, height);
    const left = 52;
    const right = 10;
    const top = 8;
    const bottom = 34;
    const plotW = width - left - right;
    const plotH = height - top - bottom;
    const { xMax, yMin, yMax } = this.bounds();
    const sx = (x) => left + (x / xMax) * plotW;
    const sy = (y) => top + plotH - ((y - yMin) / (yMax - yMin)) * plotH;

    ctx.font = '11px system-ui, sans-serif';
    ctx.fillStyle = '#57606a';
    ctx.strokeStyle = '#d8dee4';
    ctx.lineWidth = 1;
    const xStep = niceStep(xMax, Math.max(2, Math.floor(plotW / 70)));
    ctx.textAlign = 'center';
    ctx.textBaseline = 'top';
    for (let x = 0; x <= xMax + 1e-9; x += xStep) {
      ctx.beginPath();
      ctx.moveTo(sx(x), top);
      ctx.lineTo(sx(x), top + plotH);
      ctx.stroke();
      ctx.fillText(formatTick(x, xStep), sx(x), top + plotH + 3);
    }
    const yStep = niceStep(yMax - yMin, Math.max(2, Math.floor(plotH / 30)));
    ctx.textAlign = 'right';
    ctx.textBaseline = 'middle';
    for (let y = Math.ceil(yMin / yStep) * yStep; y <= yMax; y += yStep) {
      ctx.beginPath();
      ctx.moveTo(left, sy(y));
      ctx.lineTo(left + plotW, sy(y));
      ctx.stroke();
      ctx.fillText(formatTick(y, yStep), left - 4, sy(y));
    }
    ctx.textAlign = 'center';
    ctx.textBaseline = 'bottom';
    ctx.fillText(this.xLabel, left + plotW / 2, height - 1);
    ctx.save();
    ctx.translate(11, top + plotH / 2);
    ctx.rotate(-Math.PI / 2);
    ctx.textBaseline = 'middle';
    ctx.fillText(this.yLabel, 0, 0);
    ctx.restore();

    // Bands first, under every line: one translucent rectangle per step.
    ctx.globalAlpha = 0.16;
    for (const s of this.series) {
      const band = s.band ?? [];
      ctx.fillStyle = s.color;
      for (let k = 0; k + 1 < band.length; ++k) {
        const [x, low, high] = band[k];
        ctx.fillRect(sx(x), sy(high), sx(band[k + 1][0]) - sx(x), sy(low) - sy(high));
      }
    }
    ctx.globalAlpha = 1;
    ctx.lineWidth = 2;
    for (const s of this.series) {
      if (s.points.length === 0) continue;
      ctx.strokeStyle = s.color;
      ctx.beginPath();
      let [px, py] = s.points[0];
      ctx.moveTo(sx(px), sy(py));
      for (let k = 1; k < s.points.length; ++k) {
        const [x, y] = s.points[k];
        ctx.lineTo(sx(x), sy(py));
        ctx.lineTo(sx(x), sy(y));
        px = x;
        py = y;
      }
      if (s.extendTo && s.extendTo > px) ctx.lineTo(sx(s.extendTo), sy(py));
      ctx.stroke();
    }
  }
}
