// The play area's markup: the view with what sits on it (the state, the view options and key,
// the active tool, a fall and a notice, kept clear of the animal), the measures right under it,
// the time controls, the footfall strip and the controls column (presets, turn direction,
// sliders). Built into the root the page gives, so a page, an embed or a custom element can each
// host one. The outputs update several times a second and are no live regions (a screen reader
// would chatter): a status line says when the verdict changes, a few seconds apart at most.

const SPEED_OPTIONS = [['0.1', '0.1×'], ['0.25', '0.25×'], ['0.5', '0.5×'], ['1', '1×'], ['2', '2×'], ['4', '4×']];

const MORE = [
  ['out-stage', 'Start-up'], ['out-mode', 'Steered by'], ['out-judged', 'Judged over'], ['out-spread', 'Curvature spread'],
  ['out-position', 'Position (x, y)'], ['out-heading', 'Heading'],
  ['out-stride', 'Stride frequency'], ['out-duty-lf', 'Duty factor LF'], ['out-duty-rf', 'Duty factor RF'],
  ['out-duty-lh', 'Duty factor LH'], ['out-duty-rh', 'Duty factor RH'], ['out-ratio-fore', 'Fore inner/outer'],
  ['out-ratio-hind', 'Hind inner/outer'], ['perf-model', 'Model per frame'], ['perf-draw', 'Drawing per frame'],
];

const row = ([id, label]) => `<div><label for="${id}">${label}</label><output id="${id}" aria-live="off">–</output></div>`;

export const PLAY_AREA_HTML = `
<div class="pa-stage">
  <canvas id="view" role="img" aria-label="Top view of the model: body, paws, support polygon and the path of its centre of mass"></canvas>
  <p class="pa-state"><span class="visually-hidden">State: </span><output id="out-state" aria-live="off">Loading…</output></p>
  <p id="announce-state" class="visually-hidden" role="status"></p>
  <p class="pa-clock"><label for="out-time">Time</label> <output id="out-time" aria-live="off">0.00 s</output></p>
  <div class="pa-tool" id="tool-chip" hidden>
    <span id="tool-text"></span>
    <button type="button" id="tool-done">Done</button>
  </div>
  <div class="pa-view-menu">
    <button type="button" id="view-toggle" class="chip" aria-expanded="false" aria-controls="view-panel">View and key</button>
    <div id="view-panel" class="pa-panel" hidden>
      <fieldset class="view-options">
        <legend>View</legend>
        <label><input type="checkbox" id="follow" checked> Follow the animal (off: the whole walk)</label>
        <label><input type="checkbox" id="show-forces"> Force arrows</label>
        <label><input type="checkbox" id="show-loads"> Limb loads</label>
      </fieldset>
      <h3 class="small">Key</h3>
      <ul id="key" class="legend"></ul>
    </div>
  </div>
  <div class="pa-messages" id="messages">
    <div class="pa-notice" id="notice" hidden>
      <p id="url-message" role="status"></p>
      <button type="button" id="notice-close" aria-label="Close this message">×</button>
    </div>
    <div id="failure" class="pa-fall" role="alert" hidden>
      <p id="failure-text"></p>
      <div class="buttons">
        <button type="button" id="recover-reset">Reset</button>
        <button type="button" id="recover-backoff">Turn less and reset</button>
      </div>
      <p id="backoff-text" class="hint" hidden></p>
    </div>
  </div>
</div>
<div class="pa-measures" role="group" aria-label="Measures">
  <div class="m"><label for="out-speed">Speed</label><output id="out-speed" aria-live="off">–</output></div>
  <div class="m"><label for="out-curvature">Curvature</label><output id="out-curvature" aria-live="off">–</output></div>
  <div class="m"><label for="out-radius">Turning radius</label><output id="out-radius" aria-live="off">–</output></div>
  <div class="m-more">
    <button type="button" id="more-toggle" class="chip" aria-expanded="false" aria-controls="more" aria-label="More measures">More</button>
    <div id="more" class="pa-panel pa-more" role="group" aria-label="More measures" hidden>
      ${MORE.map(row).join('\n      ')}
    </div>
  </div>
</div>
<div class="pa-time" role="group" aria-label="Time controls">
  <button type="button" id="play" aria-pressed="true">Pause</button>
  <button type="button" id="step" aria-describedby="step-hint">Step</button>
  <span id="step-hint" class="visually-hidden">One frame, 1/60 s; with Shift, one stride</span>
  <button type="button" id="reset">Reset</button>
  <label for="speed">Sim speed</label>
  <select id="speed">${SPEED_OPTIONS.map(([v, t]) => `<option value="${v}"${v === '1' ? ' selected' : ''}>${t}</option>`).join('')}</select>
</div>
<div class="pa-footfall">
  <canvas id="footfall" role="img" aria-label="Footfall diagram of the last seconds: RH, LH, RF, LF (right hind, left hind, right fore, left fore); bars are stance"></canvas>
</div>
<div class="pa-controls">
  <div class="presets">
    <label for="preset">Try a regime</label>
    <select id="preset"><option value="">Choose…</option></select>
    <p id="preset-description" class="hint"></p>
  </div>
  <div id="manual-note" class="note" role="status" hidden>
    <p id="manual-note-text"></p>
    <button type="button" id="manual-stop">Stop: steer by hand</button>
  </div>
  <fieldset id="manual-controls" class="manual">
    <legend class="visually-hidden">Controls</legend>
    <fieldset class="turn">
      <legend>Turn toward</legend>
      <label><input type="radio" name="turn" id="turn-left" value="left" checked> Left</label>
      <label><input type="radio" name="turn" id="turn-right" value="right"> Right</label>
    </fieldset>
    <div id="sliders" class="sliders"></div>
  </fieldset>
</div>`;
