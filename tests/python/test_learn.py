# learn and estimate on NumPy arrays and DataFrames: the same model file as `stylephase learn`
# on the files, the same estimates as `stylephase estimate`, errors named as the CLI names them.
import json
import os

import numpy as np
import pandas as pd
import pytest

import stylephase as sp
from conftest import cli

REC = "scenes/recordings"
DEMOS = [f"{REC}/step_normal_{s}.csv" for s in (39, 42, 46)]
COLS = [f"user.joints.angle[{k}]" for k in (2, 3, 4, 8, 9, 10)]


def read(path):
    return pd.read_csv(path, comment="#", float_precision="round_trip")


@pytest.fixture(scope="module")
def cli_model(tmp_path_factory):
    d = tmp_path_factory.mktemp("learn")
    m = str(d / "cli.model")
    cli("learn", *DEMOS, "--units", "rad", "--columns", ",".join(COLS), "--styles", "2", "--restarts", "1",
        "-o", m, check=True)
    return m


def payload(path, sources=None):
    """The model file's JSON payload without its creation time (and with the sources renamed)."""
    text = open(path).read()
    doc = json.loads(text[text.index("\n", text.index("payload")) + 1:])
    doc["provenance"].pop("created_utc")
    text = json.dumps(doc)
    for old, new in (sources or {}).items():
        text = text.replace(old, new)
    return text


def test_learn_on_dataframes_equals_the_cli(cli_model, tmp_path):
    frames = [read(p)[["t"] + COLS] for p in DEMOS]
    model = sp.learn(frames, styles=2, restarts=1)
    out = str(tmp_path / "py.model")
    model.save(out)
    as_data = {p: f"<data {k}>" for k, p in enumerate(DEMOS)}
    assert payload(out) == payload(cli_model, as_data)
    assert "<data 0>" in payload(out)
    assert model.styles == 2 and model.channels == COLS
    assert [q["source"] for q in model.report["sequences"]] == ["<data 0>", "<data 1>", "<data 2>"]
    assert 0.5 < model.report["energy_kept"] <= 1.0
    # 2-D arrays (time first) with `columns`, and files, give the same model
    arrays = [f.to_numpy() for f in frames]
    sp.learn(arrays, columns=COLS, styles=2, restarts=1, out=str(tmp_path / "a.model"))
    assert payload(str(tmp_path / "a.model")) == payload(cli_model, as_data)
    sp.learn(DEMOS, columns=COLS, units="rad", styles=2, restarts=1, out=str(tmp_path / "f.model"))
    assert payload(str(tmp_path / "f.model")) == payload(cli_model)


def test_estimate_on_an_array_equals_the_cli(cli_model, tmp_path):
    data = f"{REC}/step_normal_42.csv"
    out = str(tmp_path / "est.csv")
    cli("estimate", "--model", cli_model, data, "--units", "rad", "--predict", "0.1", "-o", out, check=True)
    expected = pd.read_csv(out)
    model = sp.load_pattern_model(cli_model)
    got = sp.estimate(model, read(data)[["t"] + COLS], predict=0.1)
    assert list(got.columns) == list(expected.columns) == ["t", "phase", "omega", "phase_pred", "style_1", "style_2"]
    for c in expected.columns:   # the CLI writes 10 significant digits
        np.testing.assert_allclose(got[c].to_numpy(), expected[c].to_numpy(), rtol=2e-9, atol=1e-12)
    afo = sp.estimate(cli_model, read(data)[["t"] + COLS], method="afo", afo_channel=COLS[0])
    assert list(afo.columns) == ["t", "phase", "omega", "phase_pred"]


def test_learn_errors_name_the_data():
    frame = read(DEMOS[0])[["t"] + COLS]
    frame.loc[50, COLS[1]] = np.nan
    with pytest.raises(ValueError, match=r"<data 0>.*NaN"):
        sp.learn([frame, read(DEMOS[1])[["t"] + COLS]], styles=1)
    with pytest.raises(ValueError, match="no column"):
        sp.estimate(sp.learn([read(p)[["t"] + COLS] for p in DEMOS[:2]], styles=1, restarts=0),
                    read(DEMOS[2])[["t"] + COLS[:3]])
