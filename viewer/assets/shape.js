// A shape carried by the shown motions (docs/animate.md): given in world coordinates at the
// first pose, a point x is at v0 + E(t) E0^-1 (x - p0) at t, where p0, E0 are the first pose's
// first vertex and edges and v0, E(t) the motion's frame at t: F(t) F(t0)^-1 x, affine, so
// Bezier control points are carried with the curve. The file is read by the server
// (/api/shape), by the same reader as `uam animate`.

// The inverse of a 2 x 2 or 3 x 3 matrix (rows).
function inverse(m) {
  if (m.length === 2) {
    const [[a, b], [c, d]] = m, det = a * d - b * c;
    return [[d / det, -b / det], [-c / det, a / det]];
  }
  const [[a, b, c], [d, e, f], [g, h, i]] = m;
  const A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
  const det = a * A + b * B + c * C;
  return [
    [A / det, -(b * i - c * h) / det, (b * f - c * e) / det],
    [B / det, (a * i - c * g) / det, -(a * f - c * d) / det],
    [C / det, -(a * h - b * g) / det, (a * e - b * d) / det],
  ];
}

// The edges of a pose from its first vertex, as the columns of a matrix (rows).
function edgeMatrix(vertices) {
  const d = vertices.length - 1;
  return Array.from({ length: d }, (_, r) => Array.from({ length: d }, (_, c) => vertices[c + 1][r] - vertices[0][r]));
}

const apply = (m, x) => m.map((row) => row.reduce((s, v, k) => s + v * x[k], 0));

// The map carrying the first pose onto `vertices`: x -> v0 + E E0^-1 (x - p0).
export function carrier(firstPose, vertices) {
  const e = edgeMatrix(vertices), e0inv = inverse(edgeMatrix(firstPose));
  const m = e.map((row) => e0inv[0].map((_, c) => row.reduce((s, v, k) => s + v * e0inv[k][c], 0)));
  return (x) => apply(m, x.map((xi, k) => xi - firstPose[0][k])).map((y, k) => y + vertices[0][k]);
}

// The SVG of the shape at the frame `vertices` (screen coordinates, 0.01 px).
export function shapeSvg(view, shape, firstPose, vertices, colour, method) {
  const carry = carrier(firstPose, vertices);
  const screen = (x) => view.toScreen(carry(x)).map((v) => v.toFixed(2)).join(" ");
  if (shape.dimension === 2) {
    return shape.paths.map((path) => {
      const d = path.map(([op, ...xs]) => {
        const pts = [];
        for (let i = 0; i + 1 < xs.length; i += 2) pts.push(screen([xs[i], xs[i + 1]]));
        return [op, ...pts].join(" ");
      }).join(" ");
      return `<path class="shape" data-method="${method}" d="${d}" fill="${colour}" fill-opacity="0.25" fill-rule="evenodd" stroke="${colour}" stroke-width="1.5"/>`;
    }).join("");
  }
  const p = shape.vertices.map((x) => screen(x));
  const d = shape.triangles.map(([a, b, c]) => `M ${p[a]} L ${p[b]} L ${p[c]} Z`).join(" ");
  return `<path class="shape" data-method="${method}" d="${d}" fill="none" stroke="${colour}" stroke-width="0.6" stroke-opacity="0.8"/>`;
}

// The shape scaled uniformly and moved so that its bounding box is centred on the pose's and
// fits inside it (as `uam animate --fit` places it).
export function fitted(shape, pose) {
  const points = shape.dimension === 2
    ? shape.paths.flatMap((path) => path.flatMap(([, ...xs]) => {
      const out = [];
      for (let i = 0; i + 1 < xs.length; i += 2) out.push([xs[i], xs[i + 1]]);
      return out;
    }))
    : shape.vertices;
  if (points.length === 0) return shape;
  const d = shape.dimension;
  const box = (ps) => Array.from({ length: d }, (_, k) =>
    [Math.min(...ps.map((p) => p[k])), Math.max(...ps.map((p) => p[k]))]);
  const from = box(points), to = box(pose);
  let s = Infinity;
  for (let k = 0; k < d; ++k)
    if (from[k][1] > from[k][0]) s = Math.min(s, (to[k][1] - to[k][0]) / (from[k][1] - from[k][0]));
  if (!Number.isFinite(s)) s = 1;
  const move = (p) => p.map((x, k) => (x - (from[k][0] + from[k][1]) / 2) * s + (to[k][0] + to[k][1]) / 2);
  if (d === 3) return { ...shape, vertices: shape.vertices.map(move) };
  return {
    ...shape,
    paths: shape.paths.map((path) => path.map(([op, ...xs]) => {
      const out = [op];
      for (let i = 0; i + 1 < xs.length; i += 2) out.push(...move([xs[i], xs[i + 1]]));
      return out;
    })),
  };
}

// An SVG document that plays the shape carried by each motion along its trail (2D): a CSS
// animation of matrix(...) keyframes per motion, each the carrier F(t) F(t0)^-1 of a trail
// frame, in world coordinates under the view's world-to-screen map, as `uam animate` writes
// one motion (docs/animate.md, "SVG animation"). `motions`: [{name, colour, times, frames}].
export function animationSvg(view, shape, firstPose, ps, motions, seconds) {
  const n = (x) => Number(x.toPrecision(12));
  const toScreen = `matrix(${n(view.ppu)} 0 0 ${n(-view.ppu)} ${n(view.width / 2 - view.center[0] * view.ppu)} ${n(view.height / 2 + view.center[1] * view.ppu)})`;
  const d = shape.paths.map((path) => path.map(([op, ...xs]) => [op, ...xs.map(n)].join(" ")).join(" "));
  let style = "", body = "";
  motions.forEach((m, i) => {
    const keyframes = m.frames.map((vertices, k) => {
      const carry = carrier(firstPose, vertices);
      const o = carry([0, 0]), ex = carry([1, 0]), ey = carry([0, 1]);
      const c = [ex[0] - o[0], ex[1] - o[1], ey[0] - o[0], ey[1] - o[1], o[0], o[1]].map(n);
      return `  ${(100 * k / (m.frames.length - 1)).toFixed(6)}% { transform: matrix(${c.join(", ")}); }`;
    });
    style += `@keyframes uam-motion-${i} {\n${keyframes.join("\n")}\n}\n` +
      `.uam-carried-${i} { animation: uam-motion-${i} ${n(seconds)}s linear infinite; transform-box: view-box; transform-origin: 0 0; }\n`;
    body += `<g class="uam-carried uam-carried-${i}" data-method="${m.name}" fill="${m.colour}" fill-opacity="0.3" fill-rule="evenodd" stroke="${m.colour}" stroke-width="1.5">` +
      d.map((x) => `<path vector-effect="non-scaling-stroke" d="${x}"/>`).join("") + "</g>\n";
  });
  const poses = ps.map((p) => `<polygon vector-effect="non-scaling-stroke" points="${p.map((q) => q.map(n).join(",")).join(" ")}" fill="none" stroke="#000" stroke-dasharray="4 3" stroke-width="1"/>`).join("");
  return `<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg" width="${view.width}" height="${view.height}" viewBox="0 0 ${view.width} ${view.height}">\n` +
    `<title>uam view: ${motions.map((m) => m.name).join(", ")}, t = ${motions[0].times[0]} to ${motions[0].times[motions[0].times.length - 1]}</title>\n` +
    `<style>\n${style}</style>\n<rect width="100%" height="100%" fill="white"/>\n<g transform="${toScreen}">\n${poses}\n${body}</g>\n</svg>\n`;
}

// Reads a shape file through the server: the shape, or an Error with the reader's message.
export async function loadShape(file) {
  const bytes = await file.arrayBuffer(); // as they are: a binary PLY is not text
  const response = await fetch(`/api/shape?name=${encodeURIComponent(file.name)}`, {
    method: "POST",
    headers: { "Content-Type": "application/octet-stream" },
    body: bytes,
  });
  const answer = JSON.parse(await response.text());
  if (response.status !== 200) throw new Error(answer.message);
  return answer;
}
