"""A signal during a long call: its handler's exception must end the call soon, as Ctrl-C
(KeyboardInterrupt) would."""
import signal
import time

import pytest


class Alarm(Exception):
    pass


def ends_on_signal(call, after=0.3, within=5.0):
    """Runs call() with SIGALRM raised `after` seconds in; asserts that Alarm ends it within `within` s."""
    def handler(signum, frame):
        raise Alarm()

    previous = signal.signal(signal.SIGALRM, handler)
    try:
        signal.setitimer(signal.ITIMER_REAL, after)
        started = time.perf_counter()
        with pytest.raises(Alarm):
            call()
        assert time.perf_counter() - started < within
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
