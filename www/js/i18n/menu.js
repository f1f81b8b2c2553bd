// The header's language menu: a button naming the page's language in short (so the header keeps
// one line at 1024 px) and a list naming each shipped language in itself. Choosing one opens
// the page anew in that language with the settings as they are (every word, number, `lang` and
// `dir` change at once, as on arrival). Keyboard: Enter or Space opens it on the current
// language, the arrow keys move, Escape closes it; a click elsewhere closes it too.

import { LOCALES } from './locales.js';

/**
 * @param {HTMLButtonElement} button the menu's button; @param {HTMLElement} menu its list (a
 * <ul>, hidden while closed); @param i18n the page's words; @param {(code: string) => string}
 * linkTo the page's link with its settings in the language `code`
 */
export function bindLanguageMenu(button, menu, i18n, linkTo) {
  const here = LOCALES.find((l) => l.code === i18n.locale);
  button.textContent = here.short;
  button.setAttribute('aria-label', i18n.t('header.languageNow', { language: here.name }));
  button.title = i18n.t('header.language');
  menu.replaceChildren(...LOCALES.map((l) => {
    const li = document.createElement('li');
    const choice = Object.assign(document.createElement('button'), { type: 'button', lang: l.code, textContent: l.name });
    choice.dataset.locale = l.code;
    if (l.code === i18n.locale) choice.setAttribute('aria-current', 'true');
    choice.addEventListener('click', () => location.assign(linkTo(l.code)));
    li.append(choice);
    return li;
  }));
  const open = (on) => {
    menu.hidden = !on;
    button.setAttribute('aria-expanded', String(on));
  };
  button.addEventListener('click', () => {
    open(menu.hidden);
    if (!menu.hidden) menu.querySelector('[aria-current]').focus();
  });
  menu.addEventListener('keydown', (e) => {
    const items = [...menu.querySelectorAll('button')];
    const i = items.indexOf(document.activeElement);
    if (e.key === 'Escape') {
      open(false);
      button.focus();
    } else if (e.key === 'ArrowDown' || e.key === 'ArrowUp') {
      e.preventDefault();
      items[(i + (e.key === 'ArrowDown' ? 1 : items.length - 1)) % items.length].focus();
    }
  });
  document.addEventListener('click', (e) => {
    if (!menu.hidden && !menu.parentElement.contains(e.target)) open(false);
  });
}
