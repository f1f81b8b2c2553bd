// Keyboard shortcuts that leave native keyboard use of buttons, fields and tabs alone:
// Space play/pause, S a step of one frame (Shift+S: of one stride), R reset.

export function bindShortcuts(actions) {
  document.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const t = e.target;
    const tag = t?.tagName;
    const typing = tag === 'INPUT' && !['range', 'checkbox', 'radio'].includes(t.type);
    if (typing || tag === 'TEXTAREA' || tag === 'SELECT' || t?.closest?.('dialog')) return;
    const native = tag === 'BUTTON' || (tag === 'INPUT' && t.type !== 'range') || tag === 'SUMMARY' || t?.getAttribute?.('role') === 'tab';
    if (e.key === ' ' && !native) {
      e.preventDefault();
      actions.toggle();
    } else if (e.key === 's' || e.key === 'S') {
      e.preventDefault();
      actions.step(e.shiftKey);
    } else if (e.key === 'r' || e.key === 'R') {
      e.preventDefault();
      actions.reset();
    }
  });
}
