"""ldcurves.dask on a real dask.distributed LocalCluster with two worker
processes: both workers, one worker (the tasks restricted to it) and two
chunkings give the same bits, equal to the in-memory exact value. One
cluster for the module (starting one costs seconds). Skipped cleanly
without dask."""

import numpy as np
import pytest

distributed = pytest.importorskip("dask.distributed")
da = pytest.importorskip("dask.array")

import ldcurves  # noqa: E402
import ldcurves.dask as ldask  # noqa: E402


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


@pytest.mark.parametrize("method", ["CD", "periodic"])
def test_chunkings_and_workers_give_the_in_memory_bits(client, method):
    x = np.random.default_rng(4).random((600, 4))
    want = ldcurves.discrepancy(x, method=method, exact=True)
    for chunks in (100, 250):
        got = ldask.discrepancy(da.from_array(x, chunks=(chunks, 4)), method=method)
        assert got == want, (chunks, got, want)
    one = sorted(client.scheduler_info()["workers"])[0]
    lazy = ldask.discrepancy(da.from_array(x, chunks=(150, 4)), method=method, compute=False)
    assert client.compute(lazy, workers=[one]).result() == want
    # and weights travel with the tasks
    w = [1.0, 0.5, 0.25, 0.125]
    got = ldask.discrepancy(da.from_array(x, chunks=(200, 4)), method=method, weights=w)
    assert got == ldcurves.discrepancy(x, method=method, weights=w, exact=True)


def test_bad_blocks_name_the_block_and_row(client):
    x = np.random.default_rng(1).random((300, 2))
    x[217, 1] = 1.5
    with pytest.raises(ValueError, match=r"block 2: row 217 \(row 17 of the block\), column 1"):
        ldask.discrepancy(da.from_array(x, chunks=(100, 2)))
    x[217, 1] = np.nan
    with pytest.raises(ValueError, match="row 217"):
        ldask.discrepancy(da.from_array(x, chunks=(100, 2)))
    with pytest.raises(ValueError, match="second axis"):
        ldask.discrepancy(da.from_array(np.full((10, 4), 0.5), chunks=(5, 2)))


@pytest.mark.parametrize("method", ["CD", "L2-star"])
def test_appended_blocks_give_the_bits_of_the_whole_set(client, method):
    """update_discrepancy computes only the new pairs; the value has the
    bits of the whole set at once (dask and in memory), chained twice, the
    second time with one numpy row (scipy's update of a single point)."""
    rng = np.random.default_rng(12)
    x, y, z = rng.random((400, 3)), rng.random((170, 3)), rng.random(3)
    xd, yd = da.from_array(x, chunks=(100, 3)), da.from_array(y, chunks=(70, 3))
    s = ldask.discrepancy(xd, method=method, state=True)
    assert (s.n, s.d, s.method) == (400, 3, method)
    assert s.value == ldask.discrepancy(xd, method=method) == ldcurves.discrepancy(x, method=method, exact=True)
    s2 = ldask.update_discrepancy(yd, xd, s)
    xy = np.vstack([x, y])
    assert s2.n == 570
    assert s2.value == ldcurves.discrepancy(xy, method=method, exact=True)
    assert s2.value == ldask.discrepancy(da.from_array(xy, chunks=(190, 3)), method=method)
    s3 = ldask.update_discrepancy(z, da.from_array(xy, chunks=(300, 3)), s2)
    assert s3.value == ldcurves.discrepancy(np.vstack([xy, z]), method=method, exact=True)
    # the state pickles (it is plain data) and the kernel travels with it
    import pickle

    assert pickle.loads(pickle.dumps(s3)) == s3
    w = [1.0, 0.5, 0.25]
    sw = ldask.discrepancy(xd, method=method, weights=w, state=True)
    got = ldask.update_discrepancy(yd, xd, sw).value
    assert got == ldcurves.discrepancy(xy, method=method, weights=w, exact=True)


def test_update_refuses_what_does_not_fit(client):
    rng = np.random.default_rng(2)
    x = da.from_array(rng.random((200, 2)), chunks=(100, 2))
    s = ldask.discrepancy(x, state=True)
    y = rng.random((90, 2))
    y[45, 0] = -0.5
    # the third block (x has blocks 0 and 1), row 245 of the whole set
    with pytest.raises(ValueError, match=r"block 2: row 245 \(row 45 of the block\), column 0"):
        ldask.update_discrepancy(y, x, s)
    with pytest.raises(ValueError, match="state is of 200 points in d = 2, x has shape"):
        ldask.update_discrepancy(np.full((3, 2), 0.5), x[:150], s)
    with pytest.raises(ValueError, match="y has 3 coordinates per row, x has 2"):
        ldask.update_discrepancy(np.full((3, 3), 0.5), x, s)
    with pytest.raises(ValueError, match="state must be the DiscrepancyState"):
        ldask.update_discrepancy(np.full((3, 2), 0.5), x, 0.1)


def test_star_bounds_are_certified_and_do_not_depend_on_the_workers(client):
    """Slabs of the bound search as tasks: the merged bounds bracket the
    exact value within the gap for every number of slabs, the lower bound
    is attained by its box (recounted here), and one worker, two workers
    and another chunking give the same result."""
    x = np.random.default_rng(9).random((400, 3))
    exact = ldcurves.star_discrepancy(x, method="exact").lower
    xd = da.from_array(x, chunks=(150, 3))
    for parts in (1, 3, 8):
        b = ldask.star_bounds(xd, gap=0.02, parts=parts)
        assert b.lower <= exact <= b.upper and b.upper - b.lower <= 0.02 + 1e-12, (parts, b, exact)
        assert not b.exact and b.method == "bounds"
        r = b.box.corner
        inside = np.all(x <= r, axis=1) if b.box.kind == "closed" else np.all(x < r, axis=1)
        local = inside.mean() - np.prod(r) if b.box.kind == "closed" else np.prod(r) - inside.mean()
        assert local == pytest.approx(b.lower, abs=1e-15)
    want = ldask.star_bounds(xd, gap=0.02, parts=5)
    one = sorted(client.scheduler_info()["workers"])[0]
    lazy = ldask.star_bounds(da.from_array(x, chunks=(400, 3)), gap=0.02, parts=5, compute=False)
    got = client.compute(lazy, workers=[one]).result()
    assert (got.lower, got.upper, tuple(got.box.corner)) == (want.lower, want.upper, tuple(want.box.corner))


def test_star_bounds_refuse_bad_input(client):
    x = np.random.default_rng(3).random((120, 2))
    x[70, 0] = np.nan
    with pytest.raises(ValueError, match=r"block 1: row 70 \(row 20 of the block\), column 0"):
        ldask.star_bounds(da.from_array(x, chunks=(50, 2)))
    ok = da.from_array(np.full((10, 2), 0.5), chunks=(5, 2))
    with pytest.raises(ValueError, match="parts = 0"):
        ldask.star_bounds(ok, parts=0)
    with pytest.raises(ValueError, match="gap = -1"):
        ldask.star_bounds(ok, gap=-1)
