"""deg.Generator steps the same core as the command line: its run on a numpy array equals
`deg replay` of the same samples, bit for bit; bad input raises a clear exception."""

import csv
import json
import threading

import numpy as np
import pytest

import deg

DT = 1e-3
STEPS = 3000


def paper_samples():
    """λ = 3 − 0.5 cos 2πt and the battery ramp to 1 kV over 0.5 s, every 1 ms from t = 0."""
    t = np.arange(STEPS + 1) * DT
    stretch = 3.0 - 0.5 * np.cos(2.0 * np.pi * t)
    battery = 1000.0 * np.minimum(1.0, t / 0.5)
    return t, stretch, battery


def write_trace(path, t, stretch, battery):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time_s", "stretch", "battery_v"])
        for row in zip(t, stretch, battery):
            w.writerow([repr(float(v)) for v in row])


def read_series(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], np.array(rows[1:], dtype=float)
    return {name: body[:, i] for i, name in enumerate(header)}


@pytest.fixture(scope="module")
def replayed(tmp_path_factory, deg_cli):
    """`deg replay` of the paper's samples: (time series, cycle rows)."""
    d = tmp_path_factory.mktemp("replay")
    t, stretch, battery = paper_samples()
    write_trace(d / "trace.csv", t, stretch, battery)
    rows = json.loads(deg_cli("replay", str(d / "trace.csv"), "--model", "ve",
                              "--out", str(d / "series.csv"), "--format", "json"))
    return read_series(d / "series.csv"), rows


def test_run_equals_deg_replay_bit_for_bit(replayed):
    series, rows = replayed
    t, stretch, battery = paper_samples()
    g = deg.Generator(model="ve", initial_stretch=stretch[0], initial_battery_v=battery[0])
    out = g.run(stretch[1:], DT, battery_v=battery[1:])
    assert list(out) == list(series)
    for name, column in out.items():
        np.testing.assert_array_equal(column, series[name][1:], err_msg=name)
    assert out["flags"].dtype == np.uint16
    # The stepping Generator lists the cycles closed so far; `deg replay` of the whole trace
    # also reports the stretch after its last minimum, as a partial row.
    assert g.cycles == [r for r in rows if not r["partial"]]
    assert len(rows) == 3 and rows[-1]["partial"] and len(g.cycles) == 2


def test_deg_replay_of_arrays_equals_the_command_line(replayed):
    series, rows = replayed
    t, stretch, battery = paper_samples()
    got = deg.replay(stretch, dt_s=DT, battery_v=battery, model="ve")
    for name, column in got["series"].items():
        np.testing.assert_array_equal(column, series[name], err_msg=name)
    assert got["cycles"] == rows
    by_times = deg.replay(stretch, times_s=t, battery_v=battery, model="ve")
    np.testing.assert_array_equal(by_times["series"]["phi_c_v"], series["phi_c_v"])


def test_chunks_and_single_steps_give_the_same_run():
    _, stretch, battery = paper_samples()
    whole = deg.Generator(model="vc").run(stretch[1:], DT, battery[1:])
    g = deg.Generator(model="vc")
    first = g.run(stretch[1:1001], DT, battery[1:1001])
    rest = g.run(stretch[1001:], DT, battery[1001:])
    np.testing.assert_array_equal(np.concatenate([first["charge_c"], rest["charge_c"]]),
                                  whole["charge_c"])
    h = deg.Generator(model="vc")
    for k in range(1, 201):
        out = h.step(stretch[k], battery[k], DT)
    assert out.charge_c == whole["charge_c"][199]
    assert out.stress_1_pa == whole["stress_1_pa"][199]
    assert out.time_s == pytest.approx(0.2, rel=1e-15)
    assert len(out.viscous_stretch) == 1 == h.branches


def test_window_and_cycles_are_in_kj_per_m3():
    _, stretch, battery = paper_samples()
    g = deg.Generator(model="vc")
    g.run(stretch[1:1001], DT, battery[1:1001])
    g.reset_window()
    g.run(stretch[1001:2001], DT, battery[1001:2001])
    w = g.window()
    # The cycle [1, 2] s closes once λ has risen past its minimum at 2 s by the hysteresis.
    g.run(stretch[2001:], DT, battery[2001:])
    c = g.cycles[-1]
    assert (c["cycle"], c["start_s"], c["duration_s"]) == (2, 1.0, 1.0)
    # The window [1, 2] s holds exactly the steps of that cycle.
    # A cycle's η is on the energy it consumed, ΔE/(E_in + W_mech − ΔU) (docs/model.md §6.6);
    # the window's is eq. (41).
    for key in deg.METRICS:
        if key != "eta":
            assert w[key] == pytest.approx(c[key], rel=1e-12, abs=1e-15), key
    consumed = w["e_in"] + w["w_mech"] - c["delta_u"]
    assert c["eta"] == pytest.approx(w["delta_e"] / consumed, rel=1e-12)
    assert w["eta"] == pytest.approx(w["delta_e"] / (w["e_in"] + w["w_mech"]), rel=1e-12)
    assert 0.0 < w["eta"] < 1.0 and w["e_out"] > 0.0


def test_f32_follows_f64_closely():
    _, stretch, battery = paper_samples()
    a = deg.Generator(model="ve", precision="f64").run(stretch[1:], DT, battery[1:])
    b = deg.Generator(model="ve", precision="f32").run(stretch[1:], DT, battery[1:])
    assert not np.array_equal(a["charge_c"], b["charge_c"])
    np.testing.assert_allclose(b["charge_c"], a["charge_c"], rtol=1e-4, atol=1e-12)


def test_bad_input_raises_clear_exceptions():
    g = deg.Generator()
    with pytest.raises(TypeError, match="unknown parameter `rext`"):
        deg.Generator(rext=1e9)
    with pytest.raises(TypeError, match="lambda_o is a drive setting"):
        deg.Generator(lambda_o=3.0)
    with pytest.raises(ValueError, match=r"mu_pa: material.shear_modulus_pa = 0: expected"):
        deg.Generator(mu_pa=0.0)
    with pytest.raises(ValueError, match="initial.stretch"):
        deg.Generator(initial_stretch=-1.0)
    with pytest.raises(ValueError, match=r"battery_v has 3 samples but stretch has 4"):
        g.run(np.full(4, 2.6), DT, battery_v=np.zeros(3))
    with pytest.raises(ValueError, match=r"stretch\[2\] = NaN: expected finite values"):
        g.run(np.array([2.6, 2.7, np.nan, 2.8]), DT)
    with pytest.raises(ValueError, match=r"dt_s = 0"):
        g.run(np.full(4, 2.6), 0.0)
    with pytest.raises(ValueError, match=r"sample 2: column `stretch`: `NaN` is not finite"):
        deg.replay([2.5, 2.6, float("nan")], dt_s=DT)
    assert g.time_s == 0.0, "a refused run leaves the generator where it was"


def test_the_gil_is_released_while_running():
    stretch = 3.0 - 0.5 * np.cos(2.0 * np.pi * np.arange(1, 400_001) * DT)
    g = deg.Generator()
    worker = threading.Thread(target=g.run, args=(stretch, DT))
    worker.start()
    ticks = 0
    while worker.is_alive():
        ticks += 1  # Python code keeps running beside the core
    worker.join()
    assert ticks > 100


def test_replay_on_the_reference_equals_the_command_line(tmp_path, deg_cli):
    t, stretch, battery = paper_samples()
    write_trace(tmp_path / "trace.csv", t, stretch, battery)
    cli = json.loads(deg_cli("replay", str(tmp_path / "trace.csv"), "--engine", "reference",
                             "--format", "json"))
    got = deg.replay(stretch, dt_s=DT, battery_v=battery, engine="reference")
    assert got["cycles"] == cli and len(cli) == 3 and cli[-1]["partial"]
    assert (got["series"]["flags"] == 0).all(), "the reference has no status bits"
