#!/usr/bin/env bash
# The mutation check (docs/TESTING.md): plants one bug at a time in a scratch copy of the tree
# (target/mutants/tree; the repository is never touched) and runs the tests that should catch
# it. A mutation is killed when those tests fail, survives when they pass. Prints one line per
# mutation and the survivors at the end; exits 1 if one survives that is not listed as
# harmless in docs/TESTING.md (HARMLESS below), 2 if a mutation no longer applies (the code it
# plants in has changed: update its pattern) or does not build.
#   scripts/mutants.sh            every mutation
#   scripts/mutants.sh NAME...    those only
# Run through `./build.sh mutants` (not part of `./build.sh test`: each Rust mutation rebuilds
# the crate, about a minute on 2 cores, the first one all dependencies). Needs dist/ (./build.sh) for the page's mutations
# and the wheel's venv (target/wheel-venv, target/python-venv: ./build.sh test) for Python's.
set -uo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
work=$repo/target/mutants
tree=$work/tree

# Tab-separated: name, file, perl substitution (-0: it may span lines), tests (cargo ARGS,
# py FILE, web FILE).
MUTATIONS=$(cat <<'LIST'
straight-tolerance	src/model/metrics.rs	s/STRAIGHT_TOLERANCE: f64 = 1e-4;/STRAIGHT_TOLERANCE: f64 = 1e-2;/	cargo --test oracles
merge-version	src/experiments/sweep_file.rs	s/if id.version != env!/if false \&\& id.version != env!/	cargo --test merge_values
width-exponent	src/experiments/scaling.rs	s/TRUNK_WIDTH_ALLOMETRY: f64 = 0.375;/TRUNK_WIDTH_ALLOMETRY: f64 = 1.0 \/ 3.0;/	cargo --test oracles
dt-unscaled	src/experiments/scaling.rs	s/let dt = base.numerics.dt \* time_scale\(&body\) \/ time_scale\(&Body::default\(\)\);/let dt = base.numerics.dt;/	cargo --test oracles --test scaling
weight-without-g	src/model/params.rs	s/\(body.mass \* body.gravity\) \/ \(t.mass \* t.gravity\)/body.mass \/ t.mass/	cargo --test oracles
froude-without-g	src/experiments/scaling.rs	s/v \* v \/ \(body.gravity \* body.height\)/v * v \/ (1000.0 * body.height)/	cargo --test oracles
tick-without-g	src/model/protocol.rs	s/\(\(body.length \/ body.gravity\) \/ \(table.length \/ table.gravity\)\)/(body.length \/ table.length)/	cargo --test oracles
python-shard-zero	python/src/sweep.rs	s/if k == 0 \|\| n == 0 \|\| k > n/if n == 0 || k > n/	py python/tests/test_sweep.py
element-axial-shift	www/quadturn-sim.js	s/if \(controlNames.includes\(name\)\) \{/if (controlNames.includes(name) \&\& name !== 'axial-shift') {/	web tests/e2e/element.mjs
reset-lateral-force	www/js/play/play-area.js	s/this.panel.reset\(defaults\);/this.panel.reset({ ...defaults, 'lateral-force': undefined });/	web tests/e2e/page.mjs
viridis-entry	src/experiments/colour.rs	s/\[57, 86, 140\],/[57, 86, 141],/	cargo --lib colour::
holds-skips-run	src/experiments/confirm.rs	s/Ok\(settled\(setup, &cell.cell.controls\)\?\.filter\(\|k2\| \(k2 - k\).abs\(\) <= HOLD_TOLERANCE \* k.abs\(\)\)\)/Ok(Some(k))/	cargo --lib confirm::tests::a_transient_turn_does_not_hold
settle-factor	src/experiments/confirm.rs	s/SETTLE_FACTOR: f64 = 10.0;/SETTLE_FACTOR: f64 = 2.0;/	cargo --lib confirm::tests::the_confirming_run
limb-exponent	src/experiments/scaling.rs	s/LIMB_ALLOMETRY: f64 = 0.35;/LIMB_ALLOMETRY: f64 = 1.0 \/ 3.0;/	cargo --test oracles
trunk-exponent	src/experiments/scaling.rs	s/TRUNK_LENGTH_ALLOMETRY: f64 = 0.25;/TRUNK_LENGTH_ALLOMETRY: f64 = 1.0 \/ 3.0;/	cargo --test oracles
steady-relative	src/model/metrics.rs	s/STEADY_RELATIVE: f64 = 0.2;/STEADY_RELATIVE: f64 = 0.5;/	cargo --lib metrics::
lock-strides	src/model/metrics.rs	s/LOCK_MIN_STRIDES: usize = 3;/LOCK_MIN_STRIDES: usize = 1;/	cargo --lib metrics::
phase-delay	src/steering/schedule.rs	s/let at = t \+ phase \* period;/let at = t;/	cargo --lib schedule::
merge-order	src/experiments/sweep_file.rs	s/results.sort_by_key\(\|r\| r.cell.index\);/results.sort_by_key(|_| 0);/	cargo --test merge_values --test sweep_cli
shard-twice	src/experiments/sweep_file.rs	s/if let Some\(other\) = seen\[k - 1\].replace\(name\) \{/if let Some(other) = seen[k - 1].replace(name).filter(|_| false) {/	cargo --test merge_values
LIST
)
# Survivors that change nothing a user sees, each explained in docs/TESTING.md.
HARMLESS="shard-twice"

say() { echo "mutants: $*"; }

# A fresh scratch copy of the tree as it is now (uncommitted changes included), without builds.
copy_tree() {
    rm -rf "$tree" && mkdir -p "$tree"
    git ls-files -z --cached --others --exclude-standard | tar --null -T - --ignore-failed-read -cf - 2>/dev/null | tar -xf - -C "$tree"
}

# The tests of a Rust mutation, in the scratch tree with its own target directory. Built
# incrementally in 16 codegen units without LTO, so that a one-line mutation rebuilds in about a
# minute rather than four (the release profile's one unit and thin LTO); neither changes a
# floating-point result (no fast-math anywhere).
run_cargo() {
    export CARGO_TARGET_DIR="$work/target" CARGO_INCREMENTAL=1 CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 CARGO_PROFILE_RELEASE_LTO=false
    (cd "$tree" && cargo test -q --release --no-run "$@" >"$work/log" 2>&1) || return 3
    (cd "$tree" && cargo test -q --release "$@" >>"$work/log" 2>&1)
}

# Python: the package built from the scratch tree as build.sh's build_wheel builds it (its
# target directory seeded from target/python) and put ahead of the installed one on the path of the test venv.
run_py() {
    local venv=$repo/target/python-venv wheels=$work/wheels site=$work/site
    rm -rf "$wheels" "$site"
    [ -d "$work/python" ] || cp -a "$repo/target/python" "$work/python"
    (cd "$tree" && PATH="$repo/target/wheel-venv/bin:$PATH" CARGO_TARGET_DIR="$work/python" MATURIN_NO_INSTALL_RUST=1 \
        maturin build -q --release --locked --zig --compatibility manylinux2014 -m python/Cargo.toml --out "$wheels" >"$work/log" 2>&1) || return 3
    "$venv/bin/python" -m pip install -q --disable-pip-version-check --no-deps --target "$site" "$wheels"/quadturn-*.whl >>"$work/log" 2>&1 || return 3
    (cd "$repo" && PYTHONPATH="$site" "$venv/bin/python" -m pytest -q -x "$@" >>"$work/log" 2>&1)
}

# The page: dist/ copied with the mutated file in place of its copy (build_web copies www/
# into dist/ as it is), and the page's tests against it.
run_web() {
    rm -rf "$work/dist" && cp -a "$repo/dist" "$work/dist"
    cp "$tree/$file" "$work/dist/${file#www/}"
    mkdir -p "$repo/test-artifacts"
    (cd "$repo" && QUADTURN_DIST="$work/dist" node --test "$@" >"$work/log" 2>&1)
}

want=("$@")
killed=0 survived=() stale=()
copy_tree
while IFS=$'\t' read -r name file subst tests; do
    [ -n "$name" ] || continue
    if [ ${#want[@]} -gt 0 ] && ! printf '%s\n' "${want[@]}" | grep -qx "$name"; then continue; fi
    cp "$repo/$file" "$tree/$file"
    perl -0pi -e "$subst" "$tree/$file"
    if cmp -s "$repo/$file" "$tree/$file"; then
        say "$name: does not apply to $file any more"
        stale+=("$name")
        continue
    fi
    start=$SECONDS
    read -r kind args <<<"$tests"
    # shellcheck disable=SC2086
    case $kind in
        cargo) run_cargo $args ;;
        py) run_py $args ;;
        web) run_web $args ;;
    esac
    rc=$?
    cp "$repo/$file" "$tree/$file"
    if [ $rc -eq 3 ]; then
        say "$name: does not build ($((SECONDS - start)) s; $work/$name.log): fix the mutation"
        stale+=("$name")
        cp "$work/log" "$work/$name.log"
    elif [ $rc -eq 0 ]; then
        say "$name: SURVIVED ($tests, $((SECONDS - start)) s)"
        survived+=("$name")
        cp "$work/log" "$work/$name.log"
    else
        say "$name: killed ($tests, $((SECONDS - start)) s)"
        killed=$((killed + 1))
    fi
done <<<"$MUTATIONS"

say "$killed killed, ${#survived[@]} survived${survived:+: ${survived[*]}}${stale:+; ${#stale[@]} do not apply or build: ${stale[*]}}"
[ ${#stale[@]} -eq 0 ] || exit 2
for s in "${survived[@]}"; do
    grep -qw "$s" <<<"$HARMLESS" || exit 1
done
