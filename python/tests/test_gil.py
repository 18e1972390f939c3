"""run() and bench() release the GIL: two Python threads run two simulations at once. Each C++
run records when it started and ended on the monotonic clock; with the GIL held through a run
the two intervals could not overlap, whatever the machine's load."""

import threading
import forage


def in_two_threads(f):
    barrier = threading.Barrier(2)
    out = [None, None]
    errors = []

    def body(k):
        try:
            barrier.wait()
            out[k] = f(k)
        except BaseException as e:  # surfaced below, not lost in the thread
            errors.append(e)

    threads = [threading.Thread(target=body, args=(k,)) for k in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not errors, errors
    return out


def overlap(a, b):
    return max(a[0], b[0]) < min(a[1], b[1])


def test_two_runs_overlap(thesis):
    # swarm-sharing, six robots with swbfo: long enough that the second thread starts its run
    # before the first has ended.
    s = forage.load_scenario(thesis / "swarm-sharing.yaml")
    results = in_two_threads(lambda k: forage.run(s, seed=k + 1))
    a, b = ((r.started, r.finished) for r in results)
    assert overlap(a, b), (a, b)
    # Each is the run it would have been alone.
    alone = forage.run(s, seed=2)
    assert (alone.trajectories["r3"] == results[1].trajectories["r3"]).all()


def test_two_benches_overlap(thesis, tmp_path):
    def bench(k):
        df = forage.bench([thesis / "swarm-sharing.yaml"], planners=["swbfo"], seeds=[k + 1], threads=1,
                          out=tmp_path / f"b{k}")
        assert len(df) == 6
        return df.attrs["started"], df.attrs["finished"]

    a, b = in_two_threads(bench)
    assert overlap(a, b), (a, b)
