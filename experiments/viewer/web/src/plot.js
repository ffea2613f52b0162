// Time plot under the scene: one panel per list of series
// ({ label, t (s), v, color }), stacked, sharing the time axis, with a cursor
// at the time shown. Drawn on a 2-D canvas; the curves are cached in an
// offscreen canvas so moving the cursor is cheap.
export class TimePlot {
  constructor(canvas, panels) {
    this.canvas = canvas;
    this.panels = panels.filter((p) => p.length > 0);
    this.cache = document.createElement('canvas');
    let t0 = Infinity, t1 = -Infinity;
    for (const panel of this.panels) {
      for (const s of panel) {
        if (s.t.length) { t0 = Math.min(t0, s.t[0]); t1 = Math.max(t1, s.t[s.t.length - 1]); }
      }
    }
    this.t0 = Number.isFinite(t0) ? t0 : 0;
    this.t1 = t1 > this.t0 ? t1 : this.t0 + 1;
  }

  resize() {
    const ratio = window.devicePixelRatio || 1;
    this.w = Math.max(1, Math.floor(this.canvas.clientWidth * ratio));
    this.h = Math.max(1, Math.floor(this.canvas.clientHeight * ratio));
    this.canvas.width = this.cache.width = this.w;
    this.canvas.height = this.cache.height = this.h;
    this.ratio = ratio;
    this.drawCurves();
  }

  x(t) { return 60 * this.ratio + (t - this.t0) / (this.t1 - this.t0) * (this.w - 70 * this.ratio); }

  drawCurves() {
    const g = this.cache.getContext('2d');
    g.fillStyle = '#16171b';
    g.fillRect(0, 0, this.w, this.h);
    const ph = this.h / Math.max(1, this.panels.length);
    g.font = `${11 * this.ratio}px sans-serif`;
    this.panels.forEach((panel, p) => {
      const top = p * ph + 4 * this.ratio, bottom = (p + 1) * ph - 14 * this.ratio;
      let lo = Infinity, hi = -Infinity;
      for (const s of panel) for (const v of s.v) if (Number.isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
      if (!Number.isFinite(lo)) { lo = 0; hi = 1; }
      if (hi - lo < 1e-12) { hi += 0.5; lo -= 0.5; }
      const y = (v) => bottom - (v - lo) / (hi - lo) * (bottom - top);
      g.strokeStyle = '#444';
      g.strokeRect(this.x(this.t0), top, this.x(this.t1) - this.x(this.t0), bottom - top);
      g.fillStyle = '#aaa';
      g.fillText(hi.toPrecision(5), 2, top + 10 * this.ratio);
      g.fillText(lo.toPrecision(5), 2, bottom);
      panel.forEach((s, k) => {
        g.strokeStyle = s.color;
        g.lineWidth = this.ratio;
        g.beginPath();
        for (let i = 0; i < s.t.length; ++i) {
          const px = this.x(s.t[i]), py = y(s.v[i]);
          if (i === 0) g.moveTo(px, py); else g.lineTo(px, py);
        }
        g.stroke();
        if (k < 8) {
          g.fillStyle = s.color;
          g.fillText(s.label, this.x(this.t0) + 6 * this.ratio + k * 150 * this.ratio, bottom + 11 * this.ratio);
        }
      });
    });
  }

  draw(time) {
    const g = this.canvas.getContext('2d');
    g.drawImage(this.cache, 0, 0);
    g.strokeStyle = '#fff';
    g.lineWidth = this.ratio;
    g.beginPath();
    g.moveTo(this.x(time), 0);
    g.lineTo(this.x(time), this.h);
    g.stroke();
  }
}
