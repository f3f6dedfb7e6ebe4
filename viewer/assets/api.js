// The server's JSON API (docs/viewer.md): `uam eval` lines in, answers out.

async function post(path, body, type) {
  const response = await fetch(path, {
    method: "POST",
    headers: { "Content-Type": type },
    body,
  });
  const text = await response.text();
  if (response.status === 503) throw new Error(JSON.parse(text).message);
  return { status: response.status, text };
}

// The answers to `uam eval` lines (objects), in order.
export async function evalLines(lines) {
  if (lines.length === 0) return [];
  const body = lines.map((l) => JSON.stringify(l)).join("\n") + "\n";
  const { text } = await post("/api/eval", body, "application/x-ndjson");
  return text
    .split("\n")
    .filter((l) => l.length > 0)
    .map((l) => JSON.parse(l));
}

async function postJson(path, request) {
  const { text } = await post(path, JSON.stringify(request), "application/json");
  return JSON.parse(text);
}

export const state = (line) => postJson("/api/state", line);
export const existence = (request) => postJson("/api/existence", request);
export const measures = (line) => postJson("/api/measures", line);

export async function methods() {
  const response = await fetch("/api/methods");
  return (await response.json()).methods;
}

// The animation of `lines` (each with its "range" of times) carrying the shape file `shapeFile`
// (a File or Blob, sent as it is), as a Blob in `format` (glb, gif, mp4, svg, png), written by
// the server as `uam animate` writes it; throws with the server's message.
export async function animation(shapeFile, shapeName, request) {
  const form = new FormData();
  form.append("request", new Blob([JSON.stringify(request)], { type: "application/json" }), "request.json");
  form.append("shape", shapeFile, shapeName);
  const response = await fetch("/api/animate", { method: "POST", body: form });
  if (response.status !== 200) throw new Error(JSON.parse(await response.text()).message);
  return response.blob();
}
