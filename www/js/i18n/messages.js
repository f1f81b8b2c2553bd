// The message format of the string tables (locales/*.js), a subset of ICU MessageFormat:
//   {name}                                   a placeholder, filled with an argument
//   {n, plural, one {# stride} other {# strides}}   plural forms by Intl.PluralRules (also =0, =1 ...);
//                                            # is n, formatted for the locale
//   {x, select, left {...} right {...} other {...}} a choice by an argument's value
//   <code>, <kbd>, <em>, <strong>            the only markup, kept by translations as it is
// No quoting: a message never needs a literal brace. Arguments are text or numbers and are
// never read as markup. Pure functions, for the page and for the checks under Node.

const TAGS = ['code', 'kbd', 'em', 'strong'];
const TAG = new RegExp(`<(/?)(${TAGS.join('|')})>`, 'g');

/** A message's syntax tree: a list of text, tag, arg, plural, select and pound nodes. Throws
 * with the position on a syntax error. */
export function parse(message) {
  let i = 0;
  const fail = (what) => {
    throw new Error(`${what} at character ${i} of "${message}"`);
  };
  function nodes(inPlural, depth) {
    const out = [];
    let text = '';
    const flush = () => {
      if (!text) return;
      let last = 0;
      for (const m of text.matchAll(TAG)) {
        if (m.index > last) out.push({ type: 'text', value: text.slice(last, m.index) });
        out.push({ type: 'tag', close: m[1] === '/', name: m[2] });
        last = m.index + m[0].length;
      }
      if (last < text.length) out.push({ type: 'text', value: text.slice(last) });
      text = '';
    };
    while (i < message.length) {
      const c = message[i];
      if (c === '{') {
        flush();
        i++;
        out.push(argument(depth));
      } else if (c === '}') {
        if (depth === 0) fail('an unmatched }');
        break;
      } else if (c === '#' && inPlural) {
        flush();
        out.push({ type: 'pound' });
        i++;
      } else {
        text += c;
        i++;
      }
    }
    flush();
    return out;
  }
  function word() {
    const m = /^\s*([^\s,{}]+)\s*/.exec(message.slice(i));
    if (!m) fail('a name expected');
    i += m[0].length;
    return m[1];
  }
  function argument(depth) {
    const name = word();
    if (message[i] === '}') {
      i++;
      return { type: 'arg', name };
    }
    if (message[i] !== ',') fail(`"," or "}" expected after {${name}`);
    i++;
    const kind = word();
    if (kind !== 'plural' && kind !== 'select') fail(`unknown kind "${kind}" (plural or select)`);
    if (message[i] !== ',') fail(`"," expected after ${kind}`);
    i++;
    const options = {};
    for (;;) {
      const ws = /^\s*/.exec(message.slice(i))[0];
      i += ws.length;
      if (message[i] === '}') {
        i++;
        break;
      }
      const key = word();
      if (message[i] !== '{') fail(`"{" expected after the option ${key}`);
      i++;
      options[key] = nodes(kind === 'plural', depth + 1);
      if (message[i] !== '}') fail(`an option of {${name}} not closed`);
      i++;
    }
    if (!options.other) fail(`{${name}, ${kind}} has no "other" option`);
    return { type: kind, name, options };
  }
  const tree = nodes(false, 0);
  if (i < message.length) fail('an unmatched }');
  return tree;
}

const trees = new Map();
function cached(message) {
  let tree = trees.get(message);
  if (!tree) {
    tree = parse(message);
    trees.set(message, tree);
  }
  return tree;
}

/**
 * A message formatted as a list of tokens: {text} pieces and {tag, close} markup. `fmt` gives
 * number(x) (the locale's digits) and plural(n) (the locale's category).
 */
export function tokens(message, args, fmt) {
  const out = [];
  const walk = (list, n) => {
    for (const node of list) {
      if (node.type === 'text') out.push({ text: node.value });
      else if (node.type === 'tag') out.push({ tag: node.name, close: node.close });
      else if (node.type === 'pound') out.push({ text: fmt.number(n) });
      else if (node.type === 'arg') out.push({ text: show(args[node.name], fmt) });
      else if (node.type === 'plural') {
        const v = Number(args[node.name]);
        const exact = node.options[`=${v}`];
        walk(exact ?? node.options[fmt.plural(v)] ?? node.options.other, v);
      } else {
        walk(node.options[String(args[node.name])] ?? node.options.other, n);
      }
    }
  };
  walk(cached(message), undefined);
  return out;
}

function show(v, fmt) {
  if (typeof v === 'number') return fmt.number(v);
  return v === undefined || v === null ? '' : String(v);
}

/** What a message's translation must keep: its placeholders' names (also of plural and select)
 * and its markup, as sorted lists. */
export function shape(message) {
  const names = new Set();
  const tags = [];
  const walk = (list) => {
    for (const node of list) {
      if (node.type === 'tag') tags.push(`${node.close ? '/' : ''}${node.name}`);
      if (node.name && node.type !== 'tag') names.add(node.name);
      if (node.options) Object.values(node.options).forEach(walk);
    }
  };
  walk(parse(message));
  return { names: [...names].sort(), tags: tags.sort() };
}

/** The plural options of a message's plural placeholders: [{name, options}]. */
export function plurals(message) {
  const out = [];
  const walk = (list) => {
    for (const node of list) {
      if (node.type === 'plural') out.push({ name: node.name, options: Object.keys(node.options) });
      if (node.options) Object.values(node.options).forEach(walk);
    }
  };
  walk(parse(message));
  return out;
}
