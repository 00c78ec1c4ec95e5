"""The GIL is released during a run: other Python threads go on, and may run commands too."""

import threading
import time

import platebif
from conftest import relative_error

GREENHILL = 7.837347438943  # Timoshenko and Gere, Theory of Elastic Stability, sec. 2.10
BEAM_ROOT = 1.875104068711961  # clamped-free beam (Blevins, table 8-1): varpi_1^2 = BEAM_ROOT^4


def test_python_runs_while_a_command_runs():
    done = threading.Event()
    worker = threading.Thread(target=lambda: (platebif.modes({"scene.kind": "translation", "plate.c": 1}),
                                              done.set()))
    started = time.monotonic()
    worker.start()
    ticks = 0
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert done.is_set()
    # about one tick per millisecond of a run of seconds; a held GIL would allow a handful
    assert ticks > 100, (ticks, time.monotonic() - started)


def test_commands_on_two_threads_give_their_own_results():
    results = {}

    def run(name, scene):
        results[name] = platebif.modes(scene)

    threads = [threading.Thread(target=run, args=("translation", {"scene.kind": "translation", "plate.model": "strip"})),
               threading.Thread(target=run, args=("rest", {"scene.kind": "rest", "plate.model": "strip"}))]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert relative_error(results["translation"].critical_load, GREENHILL) <= 1e-8
    assert relative_error(results["rest"].varpi2[0], BEAM_ROOT**4) <= 2e-8
