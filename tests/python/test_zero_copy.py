# Signals reach NumPy without a copy: views of the run's buffer (shared memory, a base object
# that keeps the run alive, read-only), a DataFrame over the same memory, and for a 600 s run
# recorded at every step, RSS grows by much less than the arrays' size when they are taken.
import gc
import os

import numpy as np
import pytest

import stylephase as sp
from conftest import SCENES, rss_bytes

PENDULUM = os.path.join(SCENES, "pendulum.sps")


def test_signals_are_views_of_the_run():
    r = sp.load(PENDULUM).run()
    m = r.array
    a = r.signals["pendulum.arm.angle"]
    assert np.shares_memory(a, m)
    assert np.shares_memory(r.signals["pendulum.arm.velocity"], m)
    assert np.shares_memory(a, r.signals["pendulum.arm.angle"])   # every access: the same buffer
    assert not a.flags.writeable and not a.flags.owndata and a.base is not None
    with pytest.raises(ValueError):
        a[0] = 1.0
    k = list(r.signals).index("pendulum.arm.angle") - 1
    np.testing.assert_array_equal(a, m[:, k])
    assert a.strides == (m.shape[1] * 8,)
    df = r.to_pandas()
    assert np.shares_memory(df["pendulum.arm.angle"].to_numpy(), m)
    assert np.shares_memory(df.index.to_numpy(), r.signals["t"])


def test_a_view_keeps_the_run_alive():
    a = sp.load(PENDULUM).run().signals["pendulum.arm.angle"]
    gc.collect()
    expected = sp.load(PENDULUM).run().signals["pendulum.arm.angle"].copy()
    junk = [np.ones(1000) * i for i in range(200)]   # reuse freed memory, if it were freed
    np.testing.assert_array_equal(a, expected)
    del junk


def test_open_run_columns_are_views(tmp_path):
    d = str(tmp_path / "d")
    sp.load(PENDULUM).run(out=d)
    r = sp.open_run(d)
    a = r.signals["pendulum.arm.angle"]
    assert not a.flags.writeable and not a.flags.owndata
    assert np.shares_memory(a, r.signals["pendulum.arm.angle"])


def test_600_s_run_signals_without_copying():
    # 600 s recorded at every 0.5 ms step: 1.2 M rows of t + 5 columns (48 MB).
    model = sp.load(PENDULUM, set={"experiment.duration": "600 s", "experiment.record_every": "0 s",
                                   "amp": "5 deg"})
    r = model.run()
    gc.collect()
    before = rss_bytes()
    arrays = {n: r.signals[n] for n in r.signals}
    df = r.to_pandas()
    total = sum(a.nbytes for a in arrays.values())
    after = rss_bytes()
    grown = after - before
    print(f"600 s run: {r.array.shape[0]} rows, signals {total / 1e6:.1f} MB; RSS grew by "
          f"{grown / 1e6:.2f} MB taking every column and the DataFrame")
    assert r.array.shape[0] == 1_200_001
    assert total > 40e6
    assert grown < 0.05 * total
    # and the values are there (the pendulum swings about 0)
    assert abs(float(arrays["pendulum.arm.angle"].mean())) < np.radians(5)
    assert df.shape == (1_200_001, 5)
