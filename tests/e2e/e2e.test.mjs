// `node --test tests/e2e/` only picks files named like *.test.mjs: this runs both test files in
// one process, with one server and one browser (harness.mjs).
import './run.mjs';
import './page.mjs';
