// The key to the view, drawn in the view's own palette (draw.js PALETTE) as small SVG swatches,
// so that its colours, dashes and widths are the canvas's in either mode. Each entry keeps its
// swatch and its words together (one list item, no break between them).

import { PALETTE } from './draw.js';

const NS = 'http://www.w3.org/2000/svg';
const W = 28;
const H = 16;

function svg(...children) {
  const s = document.createElementNS(NS, 'svg');
  s.setAttribute('viewBox', `0 0 ${W} ${H}`);
  s.setAttribute('width', String(W));
  s.setAttribute('height', String(H));
  s.setAttribute('aria-hidden', 'true');
  s.setAttribute('class', 'swatch');
  s.append(...children);
  return s;
}

function shape(tag, attrs) {
  const e = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  return e;
}

const line = (colour, width, dash = '') => shape('line', { x1: 2, y1: H / 2, x2: W - 2, y2: H / 2, stroke: colour, 'stroke-width': width, 'stroke-dasharray': dash });
const arrow = (colour, width) => [
  shape('line', { x1: 2, y1: H / 2, x2: W - 8, y2: H / 2, stroke: colour, 'stroke-width': width }),
  shape('path', { d: `M ${W - 2} ${H / 2} L ${W - 10} ${H / 2 - 5} L ${W - 10} ${H / 2 + 5} Z`, fill: colour }),
];

/** The entries: [the words' key, swatch(P, w)] with w the palette's line unit. */
const ENTRIES = [
  ['key.stance', (P, w) => [shape('circle', { cx: W / 2, cy: H / 2, r: 5, fill: P.limbs.LF, stroke: P.limbs.LF, 'stroke-width': 2 * w })]],
  ['key.swing', (P, w) => [shape('circle', { cx: W / 2, cy: H / 2, r: 5, fill: 'none', stroke: P.limbs.LF, 'stroke-width': 2 * w })]],
  ['key.shifted', (P, w) => [shape('path', { d: `M ${W / 2} 2 L ${W / 2 + 6} ${H / 2} L ${W / 2} ${H - 2} L ${W / 2 - 6} ${H / 2} Z`, fill: 'none', stroke: P.shifted, 'stroke-width': 2 * w })]],
  ['key.support', (P, w) => [shape('rect', { x: 3, y: 2, width: W - 6, height: H - 4, fill: P.support, stroke: P.supportEdge, 'stroke-width': 2 * w })]],
  ['key.com', (P, w) => [shape('circle', { cx: W / 2, cy: H / 2, r: 5, fill: P.com, stroke: P.bg, 'stroke-width': w })]],
  ['key.trace', (P, w) => [line(P.trace, 2 * w, '6 4')]],
  ['key.propulsion', (P, w) => arrow(P.force, 2.5 * w)],
  ['key.lateral', (P, w) => arrow(P.lateral, 2.5 * w)],
  ['key.pendulum', (P, w) => arrow(P.pendulum, 3 * w)],
  ['key.course', (P, w) => [line(P.course, 1.5 * w, '10 6')]],
  ['key.goal', (P, w) => [shape('circle', { cx: W / 2, cy: H / 2, r: 5, fill: 'none', stroke: P.goal, 'stroke-width': 2.5 * w })]],
  ['key.push', (P, w) => arrow(P.push, 3 * w)],
  ['key.ghost', (P, w) => [line(P.ghost, 2.5 * w, '2 3')]],
];

/** Fill the list `ul` with the key in the normal or the projector palette, in i18n's words. */
export function drawKey(ul, contrast, i18n) {
  const P = contrast ? PALETTE.contrast : PALETTE.normal;
  ul.replaceChildren(...ENTRIES.map(([key, swatch]) => {
    const li = document.createElement('li');
    const s = svg(...swatch(P, P.line));
    li.append(s, i18n.t(key));
    return li;
  }));
  ul.classList.toggle('on-dark', contrast);
}
