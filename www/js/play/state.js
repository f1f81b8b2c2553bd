// Reading the model's state: typed-array views over wasm memory, re-created whenever memory
// grows (the old buffer is detached) or the simulation's buffers move (after a reset). One
// StateViews per simulation, so two animals on one page do not re-create each other's views.

export class StateViews {
  constructor(memory, layout) {
    this.memory = memory;
    this.layout = layout;
    this.frameView = null;
    this.traceView = null;
    this.tagView = null;
  }

  view(Type, current, ptr, length) {
    if (!current || current.buffer !== this.memory.buffer || current.byteOffset !== ptr || current.length !== length) {
      return new Type(this.memory.buffer, ptr, length);
    }
    return current;
  }

  /** The frame buffer for this simulation, refreshed now (see frameLayout()). */
  frame(sim) {
    const ptr = sim.framePtr();
    this.frameView = this.view(Float64Array, this.frameView, ptr, sim.frameLen());
    return this.frameView;
  }

  /** The COM trace: a ring of `tracePoints` (x, y) pairs, with its head and count, and the
   * parallel ring of configuration tags (what the controller was using at each point). */
  trace(sim) {
    const n = this.layout.tracePoints;
    this.traceView = this.view(Float64Array, this.traceView, sim.tracePtr(), 2 * n);
    this.tagView = this.view(Uint8Array, this.tagView, sim.traceTagPtr(), n);
    return { points: this.traceView, tags: this.tagView, head: sim.traceHead(), count: sim.traceCount(), capacity: n };
  }
}

/** The model's Controls (as readout() and params() give them, with the Rust field names) under
 * the parameter table's names, which the sliders, setControl and setControls use. */
export function namedControls(c) {
  return {
    propulsion: c.propulsion,
    bending: c.bending,
    'lateral-force': c.lateral_force,
    'lateral-shift': c.lateral_shift,
    'axial-shift': c.axial_shift,
  };
}
