#!/usr/bin/env bash
# quadturn's one entry point. Installs what it needs when it is missing.
#   ./build.sh          build the CLI (target/release/quadturn) and the web page (dist/)
#   ./build.sh serve    build, then serve dist/ on 127.0.0.1 (PORT, default 8000)
#   ./build.sh test     the whole test suite: native, Python, wasm (Node), and the page in headless Chromium
#   ./build.sh bench    the benchmarks: native and wasm standard run (and their ratio), sweeps, whole CLI
#                       processes (30-s, 300-s and 100,000-s runs, figures with their CPU time)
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

# The Python package (python/): a venv under target/ with pytest and numpy from PyPI, the wheel
# built as `pip install ./python` builds it (maturin from PyPI, in pip's build isolation), then
# its tests, which compare it with target/release/quadturn bit for bit.
test_python() {
    need_python
    local venv=target/python-venv
    [ -x "$venv/bin/python" ] || python3 -m venv "$venv"
    "$venv/bin/python" -m pip install -q --disable-pip-version-check pytest numpy
    rm -rf target/wheels
    # Its own target directory: PyO3 and numpy widen the features of shared dependencies (syn,
    # num-traits), so building it in target/release would rebuild the CLI's crate each time.
    CARGO_TARGET_DIR="$PWD/target/python" \
        "$venv/bin/python" -m pip wheel -q --disable-pip-version-check --no-deps -w target/wheels ./python
    local wheel
    wheel=$(ls target/wheels/quadturn-*.whl)
    "$venv/bin/python" -m pip install -q --disable-pip-version-check --force-reinstall --no-deps "$wheel"
    say "$(basename "$wheel"): $(wc -c < "$wheel") bytes"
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
    rm -rf dist
    mkdir -p dist/pkg
    cp -R www/index.html www/style.css www/play-area.css www/js dist/
    # The element, its declarations and styles, and a companion page that uses it.
    cp www/quadturn-sim.js www/quadturn-sim.d.ts www/quadturn-sim.css www/embed-example.html www/embed-example.css dist/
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
    say "dist/ is ready ($(wc -c < dist/pkg/quadturn_bg.wasm) bytes of wasm)"
}

# The JS package's tests: tsc from npm (tests/types, its lockfile), the tarball installed with
# npm into a scratch folder and imported under Node, the declarations against what the wasm
# returns, and the typed example.
need_typescript() {
    if [ ! -x tests/types/node_modules/.bin/tsc ]; then
        say "installing TypeScript (tests/types, from its lockfile)"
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
        need_typescript
        QUADTURN_DIST="$PWD/dist" node --test tests/types/
        need_chromium
        mkdir -p test-artifacts
        QUADTURN_DIST="$PWD/dist" node --test tests/e2e/
        say "all tests passed"
        ;;
    bench)
        # Native first: it writes its median for the wasm run's ratio (benches/wasm_speed.mjs).
        cargo bench --bench speed
        build_web
        node benches/wasm_speed.mjs dist target/bench/native_standard_run.json
        cargo bench --bench sweep
        cargo bench --bench cli
        ;;
    *)
        echo "usage: ./build.sh [build|serve|test|bench]" >&2
        exit 2
        ;;
esac
