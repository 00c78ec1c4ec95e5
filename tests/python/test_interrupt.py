"""Ctrl-C during a run: the command stops at its next safe point, Python gets KeyboardInterrupt."""

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

import platebif
from conftest import relative_error

GREENHILL = 7.837347438943  # Timoshenko and Gere, Theory of Elastic Stability, sec. 2.10
# A plate's refinement study: four series, tens of direct solves up to n = 512 (seconds).
LONG_RUN = {"scene.kind": "translation", "plate.c": 1}


def _sigint_after(seconds):
    timer = threading.Timer(seconds, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    return timer


def test_ctrl_c_interrupts_a_long_run_and_the_next_call_works():
    python_handler = signal.getsignal(signal.SIGINT)
    timer = _sigint_after(0.5)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt) as raised:
        platebif.converge(LONG_RUN)
    timer.join()
    assert "interrupted by SIGINT" in str(raised.value)
    # Python's own handler is back, and the module runs as before.
    assert signal.getsignal(signal.SIGINT) is python_handler
    result = platebif.modes({"scene.kind": "translation", "plate.model": "strip"})
    assert relative_error(result.critical_load, GREENHILL) <= 1e-8
    assert time.monotonic() - started < 300


def test_ctrl_c_after_a_run_is_pythons_again():
    platebif.modes({"scene.kind": "translation", "plate.model": "strip"})
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(5)  # Python's handler raises at the next bytecode


def test_a_second_ctrl_c_ends_the_run_at_once():
    # modes' dense eigensolves cannot stop midway (docs/exit_codes.md): the first SIGINT waits
    # for them (seconds on this plate), the second ends the process at once.
    script = textwrap.dedent("""
        import sys, platebif
        print("running", flush=True)
        platebif.modes({"scene.kind": "translation", "plate.c": 1})
        print("finished", flush=True)
    """)
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=dict(os.environ))
    assert child.stdout.readline().strip() == "running"
    time.sleep(0.5)
    child.send_signal(signal.SIGINT)
    time.sleep(0.2)
    child.send_signal(signal.SIGINT)
    output, _ = child.communicate(timeout=120)
    # the default action of the re-raised SIGINT (cli/interrupt_signal.h): killed by the signal
    assert child.returncode == -signal.SIGINT
    assert "finished" not in output
