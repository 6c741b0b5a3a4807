"""A small wave-energy study with deg: a recorded stretch trace through the core and the
reference solver, their cycles compared and plotted, and a load-resistance × frequency sweep on
a Dask cluster.

    python wave_study.py [TRACE.csv] [--out DIR] [--workers N]

TRACE.csv has the columns time_s [s], stretch [–] and optionally battery_v [V] (default: the
repository's data/sample-trace.csv, 60 s of a recorded VHB membrane). Figures are written into
DIR (default wave-study/) as PNG.
"""

import argparse
import csv
import pathlib

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import deg  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
SAMPLE = HERE.parents[2] / "data" / "sample-trace.csv"


def load_trace(path):
    """(times in s, stretch, battery voltage in V or None) from a trace CSV."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["time_s"]) for r in rows])
    stretch = np.array([float(r["stretch"]) for r in rows])
    battery = np.array([float(r["battery_v"]) for r in rows]) if "battery_v" in rows[0] else None
    return t, stretch, battery


def replay_both(t, stretch, battery):
    """The trace on the core (f64, 1 ms steps) and on the adaptive reference solver."""
    core = deg.replay(stretch, times_s=t, battery_v=battery, model="ve")
    reference = deg.replay(stretch, times_s=t, battery_v=battery, model="ve", engine="reference")
    return core, reference


def plot_replay(core, reference, out):
    s = core["series"]
    fig, ax = plt.subplots(3, 1, figsize=(8, 8), sharex=True)
    ax[0].plot(s["t_s"], s["stretch"], lw=0.8)
    ax[0].set_ylabel("stretch λ [–]")
    ax[1].plot(s["t_s"], s["phi_c_v"] * 1e-3, lw=0.8)
    ax[1].set_ylabel("membrane voltage φC [kV]")
    ax[2].plot(s["t_s"], s["stress_1_pa"] * 1e-3, lw=0.8)
    ax[2].set_ylabel("nominal stress S1 [kPa]")
    ax[2].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(out / "trace-core.png", dpi=100)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 4))
    for label, result, marker in (("core", core, "o"), ("reference", reference, "x")):
        # η is None where it is not defined (a partial cycle, stored energy not returned):
        # those cycles are left out of the plot.
        cycles = [c for c in result["cycles"] if c["eta"] is not None]
        ax.plot([c["start_s"] for c in cycles], [100 * c["eta"] for c in cycles], marker,
                label=label)
    ax.set_xlabel("cycle start [s]")
    ax.set_ylabel("efficiency η [%]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "trace-cycles.png", dpi=100)
    plt.close(fig)


def sweep_on_dask(workers):
    """η over Rext × f on a local Dask cluster (a real cluster: pass its Client instead)."""
    from distributed import Client, LocalCluster

    axes = {"frequency_hz": [0.25, 0.5, 1.0, 2.0], "rext_ohm": np.logspace(7, 10, 4)}
    settings = dict(model="ve", steps_per_cycle=200, window_start_s=10.0)
    with LocalCluster(n_workers=workers, threads_per_worker=1, dashboard_address=None) as cluster:
        with Client(cluster) as client:
            eta = deg.sweep(axes, metric="eta", client=client, **settings)
    return axes, eta


def plot_sweep(axes, eta, out):
    fig, ax = plt.subplots(figsize=(6, 4))
    for i, f in enumerate(axes["frequency_hz"]):
        ax.semilogx(axes["rext_ohm"], 100 * eta[i], "o-", label=f"f = {f} Hz")
    ax.set_xlabel("load resistance Rext [Ω]")
    ax.set_ylabel("efficiency η [%]")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "sweep-eta.png", dpi=100)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace", nargs="?", default=str(SAMPLE))
    parser.add_argument("--out", default="wave-study")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    t, stretch, battery = load_trace(args.trace)
    core, reference = replay_both(t, stretch, battery)
    plot_replay(core, reference, out)
    print(f"{len(t)} samples over {t[-1] - t[0]:.1f} s; cycles (core, reference): "
          f"{len(core['cycles'])}, {len(reference['cycles'])}")
    def percent(eta):
        return "—" if eta is None else f"{100 * eta:.3f} %"

    for c, r in list(zip(core["cycles"], reference["cycles"]))[:5]:
        print(f"  cycle {c['cycle']:2d} at {c['start_s']:6.2f} s: ΔE = {c['delta_e']:8.4f} "
              f"kJ/m³, η = {percent(c['eta'])} (reference {percent(r['eta'])})")

    axes, eta = sweep_on_dask(args.workers)
    eta = np.asarray(eta)  # an xarray.DataArray when xarray is installed
    plot_sweep(axes, eta, out)
    best = np.unravel_index(np.argmax(eta), eta.shape)
    print(f"best η on the grid: {100 * eta[best]:.2f} % at f = {axes['frequency_hz'][best[0]]} Hz,"
          f" Rext = {axes['rext_ohm'][best[1]]:.3g} Ω")
    print(f"figures in {out}/")


if __name__ == "__main__":
    main()
