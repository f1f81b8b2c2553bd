// Tabs as the ARIA pattern has them: one tab in the Tab order (the selected one), arrow keys,
// Home and End move between tabs, and each tab shows its panel. Used for the screens and for
// the steering tools.

/**
 * @param {HTMLElement} list the element with role="tablist"
 * @param {(id: string) => void} onSelect called with the chosen tab's data-tab after a change
 * @param {object} o hide: false to leave showing and hiding the panels to the caller (when
 *   panels are shared between tabs)
 * @returns {{select(id: string, focus?: boolean): void, current(): string}}
 */
export function bindTabs(list, onSelect = () => {}, { hide = true } = {}) {
  const tabs = [...list.querySelectorAll('[role="tab"]')];
  let current = tabs.find((t) => t.getAttribute('aria-selected') === 'true')?.dataset.tab ?? tabs[0].dataset.tab;

  function select(id, focus = false) {
    const tab = tabs.find((t) => t.dataset.tab === id);
    if (!tab) return;
    for (const t of tabs) {
      const on = t === tab;
      t.setAttribute('aria-selected', String(on));
      t.tabIndex = on ? 0 : -1;
      if (!hide) continue;
      for (const pid of (t.getAttribute('aria-controls') ?? '').split(' ').filter(Boolean)) {
        const panel = document.getElementById(pid);
        if (panel) panel.hidden = !on;
      }
    }
    if (focus) tab.focus();
    const changed = id !== current;
    current = id;
    if (changed) onSelect(id);
  }

  for (const t of tabs) t.addEventListener('click', () => select(t.dataset.tab));
  list.addEventListener('keydown', (e) => {
    const i = tabs.indexOf(document.activeElement);
    if (i < 0) return;
    const next = { ArrowRight: i + 1, ArrowLeft: i - 1, Home: 0, End: tabs.length - 1 }[e.key];
    if (next === undefined) return;
    e.preventDefault();
    select(tabs[(next + tabs.length) % tabs.length].dataset.tab, true);
  });
  select(current);
  return { select, current: () => current };
}
