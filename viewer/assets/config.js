// The viewer's configuration: poses, key times, shown motions, time and view. It lives in the
// URL's fragment (shareable, reloadable) and is turned into `uam eval` lines here.

export const METHOD_COLOURS = {
  sam: "#1f77b4",
  "uam-rest": "#ff7f0e",
  "uam-mid": "#d62728",
  bisam: "#9467bd",
  polysam: "#8c564b",
  "polysam-four-point": "#bcbd22",
  polyuam: "#e377c2",
  "uam-spline": "#2ca02c",
  lerp: "#7f7f7f",
  polar: "#17becf",
  alexa: "#393b79",
};

const DEFAULT_2D = [
  [[0, 0], [1, 0], [0, 1]],
  [[2.2, 0.9], [2.9, 1.6], [1.6, 1.7]],
  [[4, 0], [3.4, 0.9], [3.1, -0.6]],
];

const DEFAULT_3D = [
  [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
  [[1.5, 1, 0.4], [2.2, 1.6, 0.5], [1.0, 1.8, 0.3], [1.6, 1.1, 1.4]],
  [[3, 0, 0], [3.2, 1, 0.2], [2.2, -0.4, 0.1], [3.4, -0.2, 1.1]],
];

export function defaultConfig() {
  return {
    dim: 2,
    poses: { 2: structuredClone(DEFAULT_2D), 3: structuredClone(DEFAULT_3D) },
    keyTimes: null, // null: uniform over [0, 1]; else one increasing time per pose, 0 .. 1
    methods: ["sam", "uam-rest", "uam-mid"],
    layout: "overlay", // or "side"
    t: 0.5,
    range: [0, 1],
    speed: 0.25, // t per second
    trails: true,
    velocities: true,
    accelerations: true,
    existence: true,
    branches: false, // every real motion (uam-rest, uam-mid, order-3) as thin trails: `"branches": "all"`
    order: 4, // order-n-rest's n (1 to 6)
    overlayMethod: "uam-mid",
    camera: { yaw: -0.6, pitch: 0.45 },
  };
}

export function poses(config) {
  return config.poses[config.dim];
}

export function keyTimes(config) {
  const n = poses(config).length;
  if (config.keyTimes && config.keyTimes.length === n) return config.keyTimes;
  return poses(config).map((_, i) => i / (n - 1));
}

export function uniformKeyTimes(config) {
  const k = keyTimes(config);
  const n = k.length;
  return k.every((x, i) => Math.abs(x - i / (n - 1)) < 1e-12);
}

// The `uam eval` line of `kind` on the configuration at `times`, or {unavailable: why}.
// Two-pose methods take the first and last pose; three-pose methods the first, the middle and
// the last (uam-mid at the middle's key time; bisam only with the middle at t = 1/2); the
// others every pose.
export function motionLine(config, kind, times) {
  const ps = poses(config);
  const k = keyTimes(config);
  const n = ps.length;
  const line = { id: kind.name, method: kind.name, times };
  if (n < kind.min_poses)
    return { unavailable: `${kind.name} takes at least ${kind.min_poses} poses (A adds one)` };
  if (kind.max_poses === 2) {
    line.poses = [ps[0], ps[n - 1]];
  } else if (kind.max_poses === 3) {
    const m = Math.floor((n - 1) / 2);
    line.poses = [ps[0], ps[m], ps[n - 1]];
    const mid = k[m];
    if (Math.abs(mid - 0.5) > 1e-12) {
      if (kind.name !== "uam-mid")
        return { unavailable: `${kind.name} needs its middle pose at t = 1/2` };
      line.key_times = [k[0], mid, k[n - 1]];
    }
  } else if (kind.min_poses === 4 && kind.max_poses === 4) {
    // order-3: exactly four poses, at their key times.
    if (n !== 4) return { unavailable: `${kind.name} takes exactly four poses (A adds one, R removes the last)` };
    line.poses = ps;
    if (!uniformKeyTimes(config)) line.key_times = k;
  } else {
    line.poses = ps;
    if (!uniformKeyTimes(config)) {
      if (kind.name !== "uam-spline")
        return { unavailable: `${kind.name} takes uniform key times only` };
      line.key_times = k;
    }
  }
  if (kind.name === "order-n-rest") {
    const n = Number(config.order);
    line.order = Number.isInteger(n) && n >= 1 && n <= 6 ? n : 4;
  }
  return { line };
}

// Where a method is defined: the closed forms and uam-spline everywhere, the blends on [0, 1].
export function definedOn(kind, t) {
  return kind.closed_form || kind.name === "uam-spline" || (t >= 0 && t <= 1);
}

export function encode(config) {
  return "#" + encodeURIComponent(JSON.stringify(config));
}

// The configuration of a URL fragment, over the defaults; the defaults if it does not parse.
export function decode(hash) {
  const config = defaultConfig();
  if (!hash || hash.length < 2) return config;
  try {
    const given = JSON.parse(decodeURIComponent(hash.slice(1)));
    return Object.assign(config, given);
  } catch (e) {
    console.warn("uam view: the URL's configuration does not parse; using the defaults");
    return config;
  }
}
