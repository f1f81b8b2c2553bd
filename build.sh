#!/usr/bin/env bash
# quadturn's one entry point. Installs what it needs when it is missing.
#   ./build.sh          build the CLI (target/release/quadturn) and the web page (dist/)
#   ./build.sh serve    build, then serve dist/ on 127.0.0.1 (PORT, default 8000)
#   ./build.sh test     the whole test suite: native, Python, wasm (Node), and the page in headless Chromium
#   ./build.sh bench    the benchmarks: native and wasm standard run (and their ratio), a 40 x 40 panel in
#                       the page against natively, sweeps, whole CLI processes (30-s, 300-s and
#                       100,000-s runs, figures with their CPU time)
#   ./build.sh wheel    the Python package's portable wheel (abi3, manylinux2014) into dist/wheels/
#   ./build.sh mutants  the mutation check (scripts/mutants.sh [NAME...]; docs/TESTING.md): plants each
#                       listed bug in a scratch copy and reports the ones the tests let live
set -euo pipefail
cd "$(dirname "$0")"

say() { echo "build.sh: $*"; }

need_wasm_target() {
    if ! rustup target list --installed 2>/dev/null | grep -qx wasm32-unknown-unknown; then
        say "installing the wasm32-unknown-unknown target"
        rustup target add wasm32-unknown-unknown
    fi
}

# The wasm-bindgen CLI must be exactly the version of the wasm-bindgen crate in Cargo.lock.
bindgen_version() {
    awk '/^name = "wasm-bindgen"$/ { getline; gsub(/version = |"/, ""); print; exit }' Cargo.lock
}

need_wasm_bindgen() {
    local want
    want=$(bindgen_version)
    if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$want" ]; then
        say "installing wasm-bindgen-cli $want (a few minutes)"
        cargo install wasm-bindgen-cli --version "$want"
    fi
}

need_wasm_pack() {
    if ! command -v wasm-pack >/dev/null 2>&1; then
        say "installing wasm-pack (a few minutes)"
        cargo install wasm-pack --locked
    fi
}

need_lint_tools() {
    for tool in rustfmt clippy; do
        if ! cargo "${tool/rustfmt/fmt}" --version >/dev/null 2>&1; then
            say "installing the $tool component"
            rustup component add "$tool"
        fi
    done
}

need_chromium() {
    if [ ! -x /usr/bin/chromium ]; then
        say "installing Debian's chromium"
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium chromium-driver >/dev/null
    fi
    if [ ! -d tests/e2e/node_modules/playwright-core ]; then
        say "installing playwright-core (driver only; it uses /usr/bin/chromium)"
        (cd tests/e2e && npm ci --no-audit --no-fund --silent)
    fi
}

# A Python with venv and pip (the machine's CPython 3.11; Debian's python3-venv otherwise).
need_python() {
    if ! python3 -m venv --help >/dev/null 2>&1 || ! python3 -m ensurepip --version >/dev/null 2>&1; then
        say "installing Debian's python3-venv"
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv >/dev/null
    fi
}

# The Python package's wheel as users get it, into directory $1: abi3 (one wheel for CPython 3.9
# and later), manylinux2014 (glibc 2.17, so older Linux than this machine's), built by maturin
# and linked by zig, both from PyPI (target/wheel-venv), and checked by auditwheel. Rust is
# needed only here, to build it; MATURIN_NO_INSTALL_RUST keeps maturin from fetching a
# toolchain of its own when cargo is missing.
build_wheel() {
    local out=$1 venv=target/wheel-venv
    need_python
    [ -x "$venv/bin/python" ] || python3 -m venv "$venv"
    "$venv/bin/python" -m pip install -q --disable-pip-version-check "maturin>=1.16,<2" ziglang auditwheel
    rm -rf "$out"
    # Its own target directory: PyO3 and numpy widen the features of shared dependencies (syn,
    # num-traits), so building it in target/release would rebuild the CLI's crate each time.
    PATH="$PWD/$venv/bin:$PATH" CARGO_TARGET_DIR="$PWD/target/python" MATURIN_NO_INSTALL_RUST=1 \
        maturin build -q --release --locked --zig --compatibility manylinux2014 -m python/Cargo.toml --out "$out"
    local wheel
    wheel=$(ls "$out"/quadturn-*.whl)
    local report
    report=$("$venv/bin/auditwheel" show "$wheel" | tr '\n' ' ')
    if ! grep -q '"manylinux_2_17_' <<<"$report"; then
        say "$wheel is not manylinux2014 (manylinux_2_17): $report"
        exit 1
    fi
    say "$(basename "$wheel"): $(wc -c < "$wheel") bytes, manylinux_2_17 (auditwheel)"
}

# The Python package (python/): the portable wheel (build_wheel) installed in a venv under
# target/ with pytest, numpy, pandas and mypy from PyPI, then its tests, which compare it with
# target/release/quadturn bit for bit.
test_python() {
    build_wheel target/wheels
    local venv=target/python-venv
    [ -x "$venv/bin/python" ] || python3 -m venv "$venv"
    "$venv/bin/python" -m pip install -q --disable-pip-version-check pytest numpy pandas mypy
    "$venv/bin/python" -m pip install -q --disable-pip-version-check --force-reinstall --no-deps target/wheels/quadturn-*.whl
    "$venv/bin/python" -m pytest -q python/tests
}

# The crate's version (Cargo.toml), for the JS package.
crate_version() {
    awk -F'"' '/^version = / { print $2; exit }' Cargo.toml
}

# dist/: the page, the <quadturn-sim> element and the JS package (dist/pkg/, which `npm pack`
# turns into a tarball), a folder any static host can serve as it is.
build_web() {
    need_wasm_target
    need_wasm_bindgen
    cargo build --profile wasm --lib --target wasm32-unknown-unknown
    # Everything but the wheels (./build.sh wheel), which this does not build.
    if [ -d dist ]; then find dist -mindepth 1 -maxdepth 1 ! -name wheels -exec rm -rf {} +; fi
    mkdir -p dist/pkg
    cp -R www/index.html www/style.css www/play-area.css www/js dist/
    # The element, its declarations and styles, and a companion page that uses it.
    cp www/quadturn-sim.js www/quadturn-sim.d.ts www/quadturn-sim.css www/embed-example.html www/embed-example.css dist/
    # The full sweep's verdicts on the paper's statements (quadturn claims), as the CLI wrote
    # them: the Tour shows each step's (www/js/tour/claims.js).
    mkdir -p dist/data
    cp docs/claims/claims.json dist/data/
    wasm-bindgen --target web --remove-name-section --remove-producers-section \
        --out-dir dist/pkg target/wasm32-unknown-unknown/wasm/quadturn.wasm
    # The package's types: wasm-bindgen's declarations with the data objects of
    # src/wasm/types.d.ts. Its InitOutput lists the raw wasm exports, whose externref arguments
    # it types `any`; nobody calls them, so `unknown` says as much. The raw module's own
    # declarations are for bundlers importing the .wasm, which --target web does not do.
    sed -i '/^export interface InitOutput/,/^}/ s/\bany\b/unknown/g' dist/pkg/quadturn.d.ts
    rm dist/pkg/quadturn_bg.wasm.d.ts
    cp www/package/views.js www/package/views.d.ts dist/pkg/
    sed "s/@VERSION@/$(crate_version)/" www/package/package.json > dist/pkg/package.json
    cp docs/API.md dist/pkg/README.md
    # Declarations for Node-only projects too, the free() guard, and <quadturn-sim> as
    # quadturn/element (www/package/finish.mjs says how).
    node www/package/finish.mjs dist
    say "dist/ is ready ($(wc -c < dist/pkg/quadturn_bg.wasm) bytes of wasm)"
}

# The JS package's tests: tsc and playwright-core from npm (tests/types, its lockfile), the
# tarball installed with npm into a scratch folder and imported under Node (its element in
# Chromium), the declarations against what the wasm returns, and the typed example.
need_typescript() {
    if [ ! -x tests/types/node_modules/.bin/tsc ] || [ ! -d tests/types/node_modules/playwright-core ]; then
        say "installing TypeScript and playwright-core (tests/types, from its lockfile)"
        (cd tests/types && npm ci --no-audit --no-fund --silent)
    fi
}

case "${1:-build}" in
    build)
        cargo build --release --bins
        build_web
        ;;
    serve)
        build_web
        port="${PORT:-8000}"
        say "serving dist/ at http://127.0.0.1:$port/ (Ctrl-C stops)"
        exec python3 -m http.server --bind 127.0.0.1 --directory dist "$port"
        ;;
    test)
        need_wasm_target
        need_lint_tools
        # The house rules first: formatting (rustfmt.toml) and lints, native and wasm.
        cargo fmt --check
        cargo clippy --release --workspace --all-targets -- -D warnings
        cargo clippy --profile wasm --lib --tests --target wasm32-unknown-unknown -- -D warnings
        cargo test --release --lib --bins --tests --examples
        cargo test --release --doc
        cargo build --release --bins
        test_python
        build_web
        need_wasm_pack
        need_wasm_bindgen
        wasm-pack test --node --release
        need_chromium
        need_typescript
        QUADTURN_DIST="$PWD/dist" node --test tests/types/
        mkdir -p test-artifacts
        QUADTURN_DIST="$PWD/dist" node --test tests/e2e/
        say "all tests passed"
        ;;
    wheel)
        build_wheel dist/wheels
        ;;
    mutants)
        # The page's mutations are tested against a copy of dist/, Python's with the test venv.
        [ -d dist/pkg ] || build_web
        [ -x target/python-venv/bin/python ] || test_python
        shift
        exec scripts/mutants.sh "$@"
        ;;
    bench)
        # Native first: it writes its median for the wasm run's ratio (benches/wasm_speed.mjs).
        cargo bench --bench speed
        build_web
        node benches/wasm_speed.mjs dist target/bench/native_standard_run.json
        # The page's 40 x 40 panel in Chromium against the same grid natively (skipped without Chromium).
        cargo build --release --bins
        node scripts/panel_bench.mjs dist
        cargo bench --bench sweep
        cargo bench --bench cli
        ;;
    *)
        echo "usage: ./build.sh [build|serve|test|bench|wheel|mutants]" >&2
        exit 2
        ;;
esac
