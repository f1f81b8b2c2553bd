// The play area's markup: the view with what sits on it (the state, the view options and key,
// the active tool, a fall and a notice, kept clear of the animal), the measures right under it,
// the time controls, the footfall strip and the controls column (presets, turn direction,
// sliders). Built into the root the page gives, so a page, an embed or a custom element can each
// host one. The outputs update several times a second and are no live regions (a screen reader
// would chatter): a status line says when the verdict changes, a few seconds apart at most.
// Its words are keys (data-i18n, data-i18n-attr) that js/i18n localize() fills for the locale.

import { SPEEDS } from '../controls/url.js';

const MORE = [
  ['out-stage', 'more.stage'], ['out-mode', 'more.mode'], ['out-judged', 'more.judged'], ['out-spread', 'more.spread'],
  ['out-position', 'more.position'], ['out-heading', 'more.heading'],
  ['out-stride', 'more.stride'], ['out-duty-lf', 'more.dutyLF'], ['out-duty-rf', 'more.dutyRF'],
  ['out-duty-lh', 'more.dutyLH'], ['out-duty-rh', 'more.dutyRH'], ['out-ratio-fore', 'more.ratioFore'],
  ['out-ratio-hind', 'more.ratioHind'], ['perf-model', 'more.perfModel'], ['perf-draw', 'more.perfDraw'],
];

const row = ([id, key]) => `<div><label for="${id}" data-i18n="${key}"></label><output id="${id}" aria-live="off">–</output></div>`;

export const PLAY_AREA_HTML = `
<div class="pa-stage">
  <canvas id="view" role="img" data-i18n-attr="aria-label:view.label"></canvas>
  <p class="pa-state"><span class="visually-hidden" data-i18n="view.stateLabel"></span> <output id="out-state" aria-live="off" data-i18n="app.loading"></output></p>
  <p id="announce-state" class="visually-hidden" role="status"></p>
  <p class="pa-clock"><label for="out-time" data-i18n="view.time"></label> <output id="out-time" aria-live="off"></output></p>
  <div class="pa-tool" id="tool-chip" hidden>
    <span id="tool-text"></span>
    <button type="button" id="tool-done" data-i18n="tool.done"></button>
  </div>
  <div class="pa-view-menu">
    <button type="button" id="view-toggle" class="chip" aria-expanded="false" aria-controls="view-panel" data-i18n="view.menu"></button>
    <div id="view-panel" class="pa-panel" hidden>
      <fieldset class="view-options">
        <legend data-i18n="view.options"></legend>
        <label><input type="checkbox" id="follow" checked> <span data-i18n="view.follow"></span></label>
        <label><input type="checkbox" id="show-forces"> <span data-i18n="view.forces"></span></label>
        <label><input type="checkbox" id="show-loads"> <span data-i18n="view.loads"></span></label>
      </fieldset>
      <h3 class="small" data-i18n="view.key"></h3>
      <ul id="key" class="legend"></ul>
    </div>
  </div>
  <div class="pa-messages" id="messages">
    <div class="pa-notice" id="notice" hidden>
      <p id="url-message" role="status"></p>
      <button type="button" id="notice-close" data-i18n-attr="aria-label:view.closeNotice">×</button>
    </div>
    <div id="failure" class="pa-fall" role="alert" hidden>
      <p id="failure-text"></p>
      <div class="buttons">
        <button type="button" id="recover-reset" data-i18n="time.reset"></button>
        <button type="button" id="recover-backoff" data-i18n="fall.backoff"></button>
      </div>
      <p id="backoff-text" class="hint" hidden></p>
    </div>
  </div>
</div>
<div class="pa-measures" role="group" data-i18n-attr="aria-label:measures.label">
  <div class="m"><label for="out-speed" data-i18n="measures.speed"></label><output id="out-speed" aria-live="off">–</output></div>
  <div class="m"><label for="out-curvature" data-i18n="measures.curvature"></label><output id="out-curvature" aria-live="off">–</output></div>
  <div class="m"><label for="out-radius" data-i18n="measures.radius"></label><output id="out-radius" aria-live="off">–</output></div>
  <div class="m-more">
    <button type="button" id="more-toggle" class="chip" aria-expanded="false" aria-controls="more" data-i18n="measures.more" data-i18n-attr="aria-label:measures.moreLabel"></button>
    <div id="more" class="pa-panel pa-more" role="group" data-i18n-attr="aria-label:measures.moreLabel" hidden>
      ${MORE.map(row).join('\n      ')}
    </div>
  </div>
</div>
<div class="pa-time" role="group" data-i18n-attr="aria-label:time.label">
  <button type="button" id="play" aria-pressed="true" data-i18n="time.pause"></button>
  <button type="button" id="step" aria-describedby="step-hint" data-i18n="time.step"></button>
  <span id="step-hint" class="visually-hidden" data-i18n="time.stepHint"></span>
  <button type="button" id="reset" data-i18n="time.reset"></button>
  <label for="speed" data-i18n="time.speed"></label>
  <select id="speed">${SPEEDS.map((v) => `<option value="${v}"${v === '1' ? ' selected' : ''}></option>`).join('')}</select>
</div>
<div class="pa-footfall">
  <canvas id="footfall" role="img" data-i18n-attr="aria-label:footfall.label"></canvas>
</div>
<div class="pa-controls">
  <div class="presets">
    <label for="preset" data-i18n="preset.label"></label>
    <select id="preset"><option value="" data-i18n="preset.choose"></option></select>
    <p id="preset-description" class="hint"></p>
  </div>
  <div id="manual-note" class="note" role="status" hidden>
    <p id="manual-note-text"></p>
    <button type="button" id="manual-stop" data-i18n="steer.stop"></button>
  </div>
  <fieldset id="manual-controls" class="manual">
    <legend class="visually-hidden" data-i18n="controls.label"></legend>
    <fieldset class="turn">
      <legend data-i18n="turn.label"></legend>
      <label><input type="radio" name="turn" id="turn-left" value="left" checked> <span data-i18n="turn.left"></span></label>
      <label><input type="radio" name="turn" id="turn-right" value="right"> <span data-i18n="turn.right"></span></label>
    </fieldset>
    <div id="sliders" class="sliders"></div>
  </fieldset>
</div>`;
