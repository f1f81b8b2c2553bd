// What the model's full sweep found for the paper's statements: `quadturn claims --out
// docs/claims` writes docs/claims/claims.json, and build.sh copies it unchanged into the page
// as data/claims.json. The Tour shows, on each step, the verdict on the statements the step
// stands for (steps.js `claims`). No verdict is written here: the page reads whatever the file
// holds, and without the file the Tour simply has no such line.

/** The verdicts a claims file gives, weakest first. A statement with any other is left out. */
export const VERDICTS = ['fails', 'partly', 'holds'];

/** The page's copy, beside js/ however the host serves it. */
export const CLAIMS_URL = new URL('../../data/claims.json', import.meta.url);

const text = (x) => (typeof x === 'string' ? x : '');

/** A claims file's statements by id: Map id -> {id, verdict, paper, source, rule, measured}
 * (text, '' where the file has none). Statements without an id or a known verdict are left
 * out; a file not of that shape gives an empty map. */
export function readClaims(json) {
  const out = new Map();
  for (const c of Array.isArray(json?.claims) ? json.claims : []) {
    if (typeof c?.id !== 'string' || !VERDICTS.includes(c.verdict)) continue;
    out.set(c.id, { id: c.id, verdict: c.verdict, paper: text(c.paper), source: text(c.source), rule: text(c.rule), measured: text(c.measured) });
  }
  return out;
}

/** The page's claims file, read (readClaims); null when it cannot be loaded or parsed. */
export async function loadClaims(url = CLAIMS_URL) {
  try {
    const res = await fetch(url);
    return res.ok ? readClaims(await res.json()) : null;
  } catch {
    return null;
  }
}

/** The sweep's verdict on a step's statements: {verdict, statements}, the verdict the weakest
 * of theirs (a step stands or falls with each of its statements); null when the step names
 * none, or the file (null: not loaded) lacks one of them. */
export function sweepVerdict(claims, ids) {
  if (!claims || !ids?.length) return null;
  const statements = ids.map((id) => claims.get(id));
  if (statements.some((s) => !s)) return null;
  const verdict = VERDICTS[Math.min(...statements.map((s) => VERDICTS.indexOf(s.verdict)))];
  return { verdict, statements };
}
