// The whole page state in the URL hash, so that a link reproduces it (docs/web.md#url-hash):
//   #v1.<base64url of deflate-raw(UTF-8 JSON {scenario, ui})>     written by the page
//   #preset=NAME[&compare=side&raw=1…]                             a preset by name (readable links), with the view
//                                                                  options that differ from the page's defaults
//   #json=<encodeURIComponent(scenario JSON)>                      a scenario, uncompressed (for hand-made links)

const b64url = {
  encode(bytes) {
    let s = '';
    for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
  },
  decode(text) {
    const s = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
    const out = new Uint8Array(s.length);
    for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
    return out;
  },
};

async function pipe(bytes, stream) {
  const out = new Blob([bytes]).stream().pipeThrough(stream);
  return new Uint8Array(await new Response(out).arrayBuffer());
}

export async function encodeHash(state) {
  const json = new TextEncoder().encode(JSON.stringify(state));
  return '#v1.' + b64url.encode(await pipe(json, new CompressionStream('deflate-raw')));
}

/**
 * A preset shown as it was loaded: `#preset=NAME`, followed by the view options (`ui` keys) whose values differ
 * from `defaults` (booleans as 1/0), so that the link still shows what the page shows.
 */
export function presetHash(name, ui = {}, defaults = {}) {
  const params = new URLSearchParams({ preset: name });
  for (const [k, v] of Object.entries(ui)) {
    if (v !== defaults[k]) params.set(k, typeof v === 'boolean' ? (v ? '1' : '0') : String(v));
  }
  return '#' + params.toString();
}

/**
 * → {scenario, ui} | {preset, ui} | null; throws on a malformed hash. A preset link's `ui` holds its further
 * parameters as text (the page checks and converts them).
 */
export async function decodeHash(hash) {
  const h = hash.replace(/^#/, '');
  if (!h) return null;
  if (h.startsWith('v1.')) {
    const bytes = await pipe(b64url.decode(h.slice(3)), new DecompressionStream('deflate-raw'));
    return JSON.parse(new TextDecoder().decode(bytes));
  }
  const params = new URLSearchParams(h);
  if (params.has('preset')) {
    const ui = {};
    for (const [k, v] of params) if (k !== 'preset') ui[k] = v;
    return { preset: params.get('preset'), ui };
  }
  if (params.has('json')) return { scenario: JSON.parse(params.get('json')) };
  throw new Error('unrecognised link: expected #v1.…, #preset=NAME or #json=…');
}
