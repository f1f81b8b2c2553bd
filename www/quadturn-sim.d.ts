// The <quadturn-sim> element (quadturn-sim.js): its attributes, properties, methods and events.

import type { ControlName, Readout, Simulation } from './pkg/quadturn.js';

/** The detail of `quadturn-invalid`: an attribute whose value was not used. */
export interface QuadturnInvalid {
  attribute: ControlName | 'controls' | 'measures' | 'speed' | 'locale';
  /** The value as given. */
  value: string;
  /** "invalid NAME = VALUE: valid range is RANGE". */
  message: string;
}

export interface QuadturnSimEventMap extends HTMLElementEventMap {
  /** The model runs (once per start). */
  'quadturn-ready': CustomEvent<null>;
  /** The model's readout, a few times a second. */
  'quadturn-readout': CustomEvent<Readout>;
  /** An attribute's value was not used (it is reported on the view and the console too). */
  'quadturn-invalid': CustomEvent<QuadturnInvalid>;
}

/**
 * `<quadturn-sim propulsion="100" bending="0.4" axial-shift="1" controls="bending,propulsion">`:
 * the model's play area on its own loop. Attributes: the controls by the parameter table's names
 * (in their units), `controls` (the sliders shown, a comma list of control names), `measures`
 * (any of speed, curvature, radius), `speed` (0.1, 0.25, 0.5, 1, 2, 4), `paused`, `projector`,
 * `locale` (en, es, de, fr, zh-CN: its words and numbers; else its page's lang, then the
 * browser's languages).
 */
export class QuadturnSim extends HTMLElement {
  static readonly observedAttributes: string[];
  /** Resolves once the model runs; rejects if it cannot start. */
  readonly ready: Promise<void>;
  /** The element's Simulation while it runs; null before it starts and once it is removed. */
  readonly simulation: Simulation | null;
  /** The model's last readout; null before the first. */
  readonly readout: Readout | null;
  readonly playing: boolean;
  play(): void;
  pause(): void;
  /** The model from its start again, with the controls it has now. */
  reset(): void;
  addEventListener<K extends keyof QuadturnSimEventMap>(type: K, listener: (this: QuadturnSim, ev: QuadturnSimEventMap[K]) => void, options?: boolean | AddEventListenerOptions): void;
  addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof QuadturnSimEventMap>(type: K, listener: (this: QuadturnSim, ev: QuadturnSimEventMap[K]) => void, options?: boolean | EventListenerOptions): void;
  removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void;
}

/** The element's tag name. */
export const TAG: 'quadturn-sim';

declare global {
  interface HTMLElementTagNameMap {
    'quadturn-sim': QuadturnSim;
  }
}
