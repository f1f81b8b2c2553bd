"""What a researcher's habits do to the package: a fork-started pool after a sweep, Ctrl-C in the
middle of a long call, a long run's footfall record. Each runs in a Python of its own, with a
deadline, so that a hang fails the test instead of hanging the suite."""

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

def deadline(args, env=None, seconds=30):
    """Run `args` in a session of its own: (exit code, stdout, stderr), or a failure after
    `seconds`, with every process of the session killed (a hung pool's workers too)."""
    proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env, start_new_session=True)
    try:
        out, err = proc.communicate(timeout=seconds)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.communicate()
        pytest.fail(f"no result in {seconds} s: hung")
    return proc.returncode, out, err


FORK = textwrap.dedent(
    """
    import multiprocessing as mp
    import quadturn

    def cells(p):
        # Three propulsions: three groups of cells, which the sweep's threads share out (one
        # group alone would run on the calling thread and never meet the pool).
        return len(quadturn.sweep(strategy="bending", propulsion=(p, p + 100, 3), intensity=(0, 0.5, 2), axial_shift=1)["cell"])

    if __name__ == "__main__":
        # The parent sweeps first, then forks: the children sweep too.
        quadturn.sweep(strategy="bending", propulsion=(300, 600, 2), intensity=(0, 0.5, 2), axial_shift=1)
        with mp.get_context("fork").Pool(2) as pool:
            print(pool.map(cells, [300, 450, 600]))
    """
)


@pytest.mark.skipif(sys.platform == "win32", reason="no fork on Windows")
@pytest.mark.parametrize("threads", [None, "1"])
def test_a_fork_started_pool_sweeps_after_a_sweep_in_the_parent(threads):
    env = {k: v for k, v in os.environ.items() if k != "RAYON_NUM_THREADS"}
    if threads:
        env["RAYON_NUM_THREADS"] = threads
    code, out, err = deadline([sys.executable, "-c", FORK], env=env, seconds=30)
    assert code == 0, err
    assert out.strip() == "[6, 6, 6]"


def interrupted(work, after=0.5):
    """Run `work` (Python source) in a Python of its own and press Ctrl-C `after` seconds into it;
    (seconds from the signal to the KeyboardInterrupt, what it printed, stderr)."""
    code = textwrap.dedent(
        f"""
        import sys, time
        import quadturn
        print("ready", flush=True)
        try:
            {work}
        except KeyboardInterrupt:
            print("interrupted", time.monotonic(), flush=True)
            sys.exit(0)
        print("finished", flush=True)
        """
    )
    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert proc.stdout.readline().strip() == "ready"
        time.sleep(after)
        sent = time.monotonic()
        proc.send_signal(signal.SIGINT)
        out, err = proc.communicate(timeout=30)
    finally:
        proc.kill()
    lines = out.split()
    assert proc.returncode == 0 and lines[:1] == ["interrupted"], (proc.returncode, out, err)
    return float(lines[1]) - sent, out, err


@pytest.mark.skipif(sys.platform == "win32", reason="SIGINT is a Unix signal")
@pytest.mark.parametrize(
    "work",
    [
        # A long run: 100000 s of simulated time, minutes of work.
        "quadturn.run(propulsion=330, lateral_force=100, axial_shift=1, duration=100000)",
        # The session's first sweep (the numpy columns not yet made): slow low-propulsion cells.
        "quadturn.sweep(strategy='bending', propulsion=(34, 100, 30), intensity=(0, 2, 30), axial_shift=[0, 1])",
        # A controller's long advance.
        "quadturn.Simulation(propulsion=330, axial_shift=1).advance(100000)",
    ],
)
def test_ctrl_c_raises_keyboard_interrupt_within_a_second(work):
    latency, _, err = interrupted(work)
    assert latency < 1.0, f"{latency:.2f} s from Ctrl-C to KeyboardInterrupt"
    assert "PanicException" not in err and "panicked" not in err, err


MEMORY = textwrap.dedent(
    """
    import resource, sys
    import quadturn
    kib = lambda: resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    before = kib()
    r = quadturn.run(propulsion=330, lateral_force=100, axial_shift=1, duration=2000)
    events = len(r["footfalls"]["t"])
    after_run = kib()
    sim = quadturn.Simulation(propulsion=330, axial_shift=1)
    sim.advance(2000)
    f = sim.footfalls()
    print(events, after_run - before, kib() - after_run, len(f["t"]))
    """
)


@pytest.mark.skipif(sys.platform == "win32", reason="resource is Unix's")
def test_a_long_runs_footfalls_cost_tens_of_bytes_an_event():
    out = subprocess.run([sys.executable, "-c", MEMORY], capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    events, run_kib, sim_kib, sim_events = map(int, out.stdout.split())
    assert events > 30000 and sim_events > 30000
    # Peak memory per event of the record: the model's own record, its copy in the outcome and
    # the numpy columns, some 130 bytes; a list of dicts took over 1100.
    for kib, n in ((run_kib, events), (sim_kib, sim_events)):
        assert kib * 1024 / n < 400, f"{kib * 1024 / n:.0f} bytes an event"
