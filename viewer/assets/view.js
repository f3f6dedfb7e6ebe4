// World <-> screen: a 2D view (centre and pixels per unit, y up) and a 3D orthographic orbit
// camera (yaw about z, pitch above the xy plane, looking at a target).

const add = (a, b) => a.map((x, i) => x + b[i]);
const sub = (a, b) => a.map((x, i) => x - b[i]);
const scale = (a, s) => a.map((x) => x * s);
const dot = (a, b) => a.reduce((s, x, i) => s + x * b[i], 0);

export class View2D {
  constructor(center, ppu, width, height) {
    Object.assign(this, { center, ppu, width, height });
  }
  toScreen(p) {
    return [
      this.width / 2 + (p[0] - this.center[0]) * this.ppu,
      this.height / 2 - (p[1] - this.center[1]) * this.ppu,
    ];
  }
  toWorld(s) {
    return [
      this.center[0] + (s[0] - this.width / 2) / this.ppu,
      this.center[1] - (s[1] - this.height / 2) / this.ppu,
    ];
  }
  // The world displacement of a drag by (dx, dy) pixels.
  worldDelta(dx, dy) {
    return [dx / this.ppu, -dy / this.ppu];
  }
  depth() {
    return 0;
  }
  // The existence grid over the visible window (x right, y up).
  grid(nx, ny) {
    const lo = this.toWorld([0, this.height]);
    const hi = this.toWorld([this.width, 0]);
    return { x: [lo[0], hi[0]], y: [lo[1], hi[1]], nx, ny };
  }
  plane() {
    return null;
  }
}

export class View3D {
  constructor(target, ppu, width, height, yaw, pitch) {
    Object.assign(this, { target, ppu, width, height, yaw, pitch });
    const cp = Math.cos(pitch);
    this.forward = [cp * Math.cos(yaw), cp * Math.sin(yaw), Math.sin(pitch)]; // towards the eye
    this.right = [-Math.sin(yaw), Math.cos(yaw), 0];
    const f = this.forward, r = this.right;
    this.up = [f[1] * r[2] - f[2] * r[1], f[2] * r[0] - f[0] * r[2], f[0] * r[1] - f[1] * r[0]];
  }
  toScreen(p) {
    const d = sub(p, this.target);
    return [this.width / 2 + dot(d, this.right) * this.ppu, this.height / 2 - dot(d, this.up) * this.ppu];
  }
  depth(p) {
    return dot(sub(p, this.target), this.forward);
  }
  // The world point at screen s, at the depth of `through`.
  toWorld(s, through = this.target) {
    const x = (s[0] - this.width / 2) / this.ppu, y = -(s[1] - this.height / 2) / this.ppu;
    const base = add(this.target, scale(this.forward, this.depth(through)));
    return add(base, add(scale(this.right, x), scale(this.up, y)));
  }
  worldDelta(dx, dy) {
    return add(scale(this.right, dx / this.ppu), scale(this.up, -dy / this.ppu));
  }
  grid(nx, ny) {
    const hw = this.width / 2 / this.ppu, hh = this.height / 2 / this.ppu;
    return { x: [-hw, hw], y: [-hh, hh], nx, ny };
  }
  // The view plane through `through`, in the grid's coordinates.
  plane(through) {
    return {
      origin: add(this.target, scale(this.forward, this.depth(through))),
      u: this.right,
      v: this.up,
    };
  }
}

// A view that shows every point of `points` with a margin.
export function fitView(dim, points, width, height, camera) {
  const lo = points[0].slice(), hi = points[0].slice();
  for (const p of points)
    for (let k = 0; k < dim; ++k) (lo[k] = Math.min(lo[k], p[k])), (hi[k] = Math.max(hi[k], p[k]));
  const center = lo.map((x, k) => (x + hi[k]) / 2);
  const extent = Math.max(...hi.map((x, k) => x - lo[k]), 1e-9);
  const ppu = (0.6 * Math.min(width, height)) / extent;
  return dim === 2
    ? new View2D(center, ppu, width, height)
    : new View3D(center, ppu, width, height, camera.yaw, camera.pitch);
}
