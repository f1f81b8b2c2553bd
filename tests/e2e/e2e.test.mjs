// `node --test tests/e2e/` only picks files named like *.test.mjs: this runs the test files in
// one process, with one server and one browser (harness.mjs).
import './run.mjs';
import './page.mjs';
import './element.mjs';
import './instrument.mjs';
import './locales.mjs';
