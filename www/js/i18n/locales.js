// The languages the page ships, in the language menu's order: the code (BCP 47; the string
// table is locales/CODE.js), the language's name in itself, its short name for the header's
// button, and `dir: 'rtl'` for a language
// written right to left (the page's CSS uses logical properties, so nothing else changes).
// Adding a language: its table, one line here (docs/TRANSLATING.md).

export const LOCALES = [
  { code: 'en', name: 'English', short: 'EN' },
  { code: 'es', name: 'Español', short: 'ES' },
  { code: 'de', name: 'Deutsch', short: 'DE' },
  { code: 'fr', name: 'Français', short: 'FR' },
  { code: 'zh-CN', name: '简体中文', short: '中文' },
];

/** The source language: every key is in its table, and a message missing elsewhere is its. */
export const SOURCE = 'en';
