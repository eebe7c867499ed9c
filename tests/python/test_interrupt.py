"""Ctrl-C and failing callbacks stop a run: KeyboardInterrupt (or the callback's exception)
is raised once the run returns, with the best result so far attached; the interpreter lives on."""

import _thread
import os
import signal
import threading
import time

import numpy as np
import pytest

import holdfast
from conftest import DATASETS

PAWN = os.path.join(DATASETS, "pawn-1248.off")


def long_search(**extra):
    # Every element visited on the pawn refined twice: the swap walks visit all 19,968
    # triangles, tens of seconds when not stopped.
    return holdfast.search(PAWN, 7, mu=0.1, refine=2, **extra)


def stop_after(seconds, action):
    timer = threading.Timer(seconds, action)
    timer.start()
    return timer


@pytest.mark.parametrize("how", ["interrupt_main", "sigint"])
def test_ctrl_c_stops_a_search(how):
    action = _thread.interrupt_main if how == "interrupt_main" else (lambda: os.kill(os.getpid(), signal.SIGINT))
    started = time.monotonic()
    timer = stop_after(0.5, action)
    with pytest.raises(KeyboardInterrupt) as raised:
        long_search()
    timer.join()
    elapsed = time.monotonic() - started
    assert elapsed < 5.0, f"took {elapsed:.1f} s to stop"
    result = raised.value.result  # the best so far, as the CLI prints it when interrupted
    assert result["command"] == "search" and len(result["elements"]) == 7
    assert result["status"] != "completed"
    # The module still works.
    assert holdfast.evaluate(PAWN, result["elements"], refine=2)["q1"] == result["q1"]


def test_a_raising_progress_callback_stops_the_search():
    calls = []

    def callback(event):
        calls.append(event)
        raise RuntimeError("enough")

    started = time.monotonic()
    with pytest.raises(RuntimeError, match="enough") as raised:
        long_search(progress=callback)
    assert time.monotonic() - started < 5.0
    assert len(calls) == 1  # not called again once it raised
    assert "elements" in raised.value.result


def test_ctrl_c_stops_evaluate_many():
    model = holdfast.load_model(PAWN)
    rng = np.random.default_rng(5)
    some = np.array([rng.choice(model.element_count, 7, replace=False) for _ in range(1000)])
    sets = np.tile(some, (300, 1))  # 300,000 sets, a minute's work on one thread
    timer = stop_after(0.3, _thread.interrupt_main)
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt) as raised:
        holdfast.evaluate_many(model, sets, threads=1)
    timer.join()
    assert time.monotonic() - started < 5.0
    assert len(raised.value.result["q1"]) == len(sets)


def test_a_keyboard_interrupt_from_the_callback_is_raised():
    def callback(event):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        long_search(progress=callback)
