"""A sweep releases the GIL: another Python thread keeps running while it computes."""

import threading
import time

import railvib


def test_another_thread_runs_during_a_sweep():
    m = railvib.load("flexible")
    speeds = [20.0 + 0.5 * k for k in range(400)]
    ticks = 0
    stop = threading.Event()

    def count():
        nonlocal ticks
        while not stop.is_set():
            ticks += 1

    worker = threading.Thread(target=count)
    worker.start()
    time.sleep(0.05)
    before = ticks
    start = time.perf_counter()
    m.sweep(speeds, method="quadrature")
    elapsed = time.perf_counter() - start
    during = ticks - before
    stop.set()
    worker.join()
    # Held, the GIL would stop the counter for the whole call (a thread switch needs the
    # holder to reach the interpreter); released, it counts throughout.
    assert elapsed > 0.05, elapsed
    assert during > 1000, (during, elapsed)
