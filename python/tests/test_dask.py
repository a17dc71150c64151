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
