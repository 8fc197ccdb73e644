"""The GIL is released while a campaign flies: another Python thread runs meanwhile, and two
threads flying campaigns at once get the campaigns one thread gets."""
import threading

import etalon
from conftest import without_timing


def test_python_runs_while_a_campaign_flies(source):
    regular = source / "examples" / "montecarlo-regular.json"
    ticks = [0]
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    try:
        before = ticks[0]
        etalon.montecarlo(regular, runs=600, threads=1, table=False)
        during = ticks[0] - before
    finally:
        stop.set()
        counter.join()
    # With the GIL held for the whole call the counter could not have moved at all.
    assert during > 1000, f"the counter advanced {during} times while the campaign flew"


def test_two_threads_fly_campaigns_at_once(source):
    regular = source / "examples" / "montecarlo-regular.json"
    singular = source / "examples" / "montecarlo-singular.json"
    alone = {p: without_timing(etalon.montecarlo(p, runs=200, threads=1, table=False)["summary"])
             for p in (regular, singular)}
    results = {}

    def fly(p):
        results[p] = without_timing(etalon.montecarlo(p, runs=200, threads=1, table=False)["summary"])

    threads = [threading.Thread(target=fly, args=(p,)) for p in (regular, singular)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == alone
