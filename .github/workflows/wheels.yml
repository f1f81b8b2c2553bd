# The Python package's wheels for Linux, macOS and Windows, for when the project is published
# (it is not run on this project's own machines, whose CI is .ci/run). Started from
# `maturin generate-ci github`; abi3 (python/Cargo.toml), so one wheel per platform serves
# CPython 3.9 and later, and each is installed and tried on the oldest and a recent CPython.
# `./build.sh wheel` builds the Linux x86_64 one locally (manylinux2014 through zig).
name: wheels

on:
  push:
    tags:
      - "v*"
  workflow_dispatch:

permissions:
  contents: read

jobs:
  linux:
    runs-on: ${{ matrix.platform.runner }}
    strategy:
      matrix:
        platform:
          - runner: ubuntu-22.04
            target: x86_64
          - runner: ubuntu-22.04-arm
            target: aarch64
    steps:
      - uses: actions/checkout@v6
      - uses: actions/setup-python@v6
        with:
          python-version: "3.9"
      - name: Build the wheel (manylinux2014)
        uses: PyO3/maturin-action@v1
        with:
          target: ${{ matrix.platform.target }}
          args: --release --locked --out dist -m python/Cargo.toml
          manylinux: "2014"
      - uses: actions/upload-artifact@v6
        with:
          name: wheels-linux-${{ matrix.platform.target }}
          path: dist

  macos:
    runs-on: ${{ matrix.platform.runner }}
    strategy:
      matrix:
        platform:
          - runner: macos-15-intel
            target: x86_64
          - runner: macos-latest
            target: aarch64
    steps:
      - uses: actions/checkout@v6
      - uses: actions/setup-python@v6
        with:
          python-version: "3.9"
      - name: Build the wheel
        uses: PyO3/maturin-action@v1
        with:
          target: ${{ matrix.platform.target }}
          args: --release --locked --out dist -m python/Cargo.toml
      - uses: actions/upload-artifact@v6
        with:
          name: wheels-macos-${{ matrix.platform.target }}
          path: dist

  windows:
    runs-on: windows-latest
    steps:
      - uses: actions/checkout@v6
      - uses: actions/setup-python@v6
        with:
          python-version: "3.9"
          architecture: x64
      - name: Build the wheel
        uses: PyO3/maturin-action@v1
        with:
          target: x64
          args: --release --locked --out dist -m python/Cargo.toml
      - uses: actions/upload-artifact@v6
        with:
          name: wheels-windows-x64
          path: dist

  # Each wheel installed without Rust and tried: a run, a small sweep, the command line.
  try:
    needs: [linux, macos, windows]
    runs-on: ${{ matrix.os }}
    strategy:
      matrix:
        os: [ubuntu-22.04, ubuntu-22.04-arm, macos-15-intel, macos-latest, windows-latest]
        python: ["3.9", "3.13"]
    steps:
      - uses: actions/setup-python@v6
        with:
          python-version: ${{ matrix.python }}
      - uses: actions/download-artifact@v7
        with:
          pattern: wheels-*
          merge-multiple: true
          path: dist
      - name: Install the wheel for this platform
        # Binary only: the wheel of dist/ (never the sdist beside it), numpy's from PyPI.
        run: python -m pip install --only-binary=:all: --find-links dist quadturn
        shell: bash
      - name: Try it
        run: |
          python -c "import quadturn; r = quadturn.run(propulsion=330, lateral_force=100, axial_shift=1); assert r['stable'], r"
          python -c "import quadturn; g = quadturn.sweep(strategy='bending', propulsion=(300, 600, 2), intensity=(0, 0.5, 2), axial_shift=1); assert g.n_cells == 4"
          quadturn --version
        shell: bash

  sdist:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v6
      - name: Build the source distribution
        uses: PyO3/maturin-action@v1
        with:
          command: sdist
          args: --out dist -m python/Cargo.toml
      - uses: actions/upload-artifact@v6
        with:
          name: wheels-sdist
          path: dist

  # On a tag: every wheel and the sdist to PyPI (trusted publishing: configure the project on
  # PyPI first).
  publish:
    if: startsWith(github.ref, 'refs/tags/')
    needs: [try, sdist]
    runs-on: ubuntu-latest
    environment: pypi
    permissions:
      id-token: write
    steps:
      - uses: actions/download-artifact@v7
        with:
          pattern: wheels-*
          merge-multiple: true
          path: dist
      - uses: pypa/gh-action-pypi-publish@release/v1
