"""A time budget for one audit check, in CPU seconds, so that no check can hang the audit silently.

sympy's ``simplify`` and ``solve`` take paths that follow Python's string hashing (the order in
which they visit a set) and sympy's random generator (the evaluation points of ``factor``), so a
check that takes a second in one process can run for minutes in another.  :func:`cpu_budget`
measures the CPU time a check spends and, in the main thread of a process on a system with
``setitimer`` (Linux), stops it once it has spent its budget: the profiling timer ``ITIMER_PROF``
(process CPU time, not wall time, so that a loaded machine does not stop a check) raises
:class:`OverBudget` in the check, and again every further CPU second if the check's code catches
it.  In any other thread the check cannot be stopped; it runs to its end and is then judged by
the CPU time its thread spent.  Workers of a ``ProcessPoolExecutor`` or a ``multiprocessing``
pool run their tasks in their own main thread, so a check there is stopped as in the main
process.  The timer counts the CPU time of every thread of the process.
"""

from __future__ import annotations

import signal
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass

# the CPU seconds a check may spend (the slowest takes about 1 s); run_checks' default
CHECK_BUDGET_S = 60.0
OVER = "exceeded its time budget of"


class OverBudget(BaseException):  # not an Exception: a check's `except Exception` lets it pass
    """Raised in a check that has spent its CPU budget."""


@dataclass
class Spent:
    """The CPU seconds a check spent, and whether that was over its budget."""

    budget: float | None
    seconds: float = 0.0
    stopped: bool = False  # the timer stopped the check

    @property
    def over(self) -> bool:
        return self.stopped or (self.budget is not None and self.seconds > self.budget)

    def reason(self, label: str) -> str:
        how = "stopped" if self.stopped else "finished after it"
        return f"{label}: {OVER} {self.budget:g} s of CPU time ({how}, {self.seconds:.1f} s spent)"


def over_budget(error: str) -> bool:
    """Whether a record's ``error`` says its check exceeded its time budget."""
    return f": {OVER} " in error


def can_stop() -> bool:
    """Whether a check run here can be stopped at its budget (the main thread, with setitimer)."""
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


@contextmanager
def cpu_budget(spent: Spent):
    """Measure the CPU time of the block into ``spent``; where :func:`can_stop`, raise
    :class:`OverBudget` in it once the process has spent ``spent.budget`` CPU seconds (None: no
    budget).  The caller catches OverBudget (it may also arrive just as the block ends)."""
    seconds = spent.budget
    if seconds is not None and not seconds > 0:
        raise ValueError(f"a check's time budget must be positive, got {seconds!r} s")
    armed = seconds is not None and can_stop()
    clock = time.process_time if armed else time.thread_time

    def stop(signum, frame):
        spent.stopped = True
        raise OverBudget

    previous, outer = signal.SIG_DFL, (0.0, 0.0)
    start = clock()
    try:
        if armed:
            previous = signal.signal(signal.SIGPROF, stop)
            outer = signal.setitimer(signal.ITIMER_PROF, seconds, 1.0)
        yield spent
    finally:
        if armed:
            _disarm(previous, outer)
        spent.seconds = clock() - start


def _disarm(previous, outer) -> None:
    """Stop the timer and put back the handler and timer found; a stop that arrives meanwhile
    (the timer fired just as the check ended) is absorbed and the steps retried: once the timer
    is stopped at most one stop is pending, so this ends."""
    while True:
        try:
            signal.setitimer(signal.ITIMER_PROF, 0)
            signal.signal(signal.SIGPROF, signal.SIG_DFL if previous is None else previous)
            if outer[0] > 0:  # a timer armed outside: give back what it had left
                signal.setitimer(signal.ITIMER_PROF, *outer)
            return
        except OverBudget:
            continue
