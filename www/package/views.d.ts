// Zero-copy views of a Simulation's state over wasm memory (views.js says when a view goes
// stale and how StateViews keeps them safe).

import type { FrameLayout, Simulation, WasmMemory } from './quadturn.js';

/** The COM trace ring and its configuration tags. */
export interface TraceView {
  /** `capacity` (x, y) pairs (cm), a ring. */
  points: Float64Array;
  /** `capacity` configuration tags (`configurations()`), parallel to `points`. */
  tags: Uint8Array;
  /** Index of the next point to be written: the oldest once the ring is full. */
  head: number;
  /** Points written so far, at most `capacity`. */
  count: number;
  capacity: number;
}

/** Views of one simulation's frame buffer and trace, re-created when memory grows or the
 * simulation's buffers move; read each right after asking for it. */
export class StateViews {
  /** @param memory the module's memory (`(await init()).memory`, a `WebAssembly.Memory`) */
  constructor(memory: WasmMemory, layout: FrameLayout);
  readonly memory: WasmMemory;
  readonly layout: FrameLayout;
  /** The frame buffer, refreshed now: read values at `layout` offsets. */
  frame(sim: Simulation): Float64Array;
  /** The COM trace ring, as it is now. */
  trace(sim: Simulation): TraceView;
}

/** The trace's points oldest first, as [x, y] pairs (cm): a copy. */
export function tracePoints(trace: TraceView): [number, number][];
