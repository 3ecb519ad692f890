"""PNG figures of the experiments, with matplotlib (the optional extra ``plot``).

The files carry no date and no version (``metadata={"Software": None}``), so the same data
draw the same bytes. Without matplotlib nothing is drawn: :func:`available` says so and the report notes it; the CSV
files carry the same data.
"""

from __future__ import annotations

from typing import Any

__all__ = ["available", "plot_curves", "plot_grid"]


_METADATA = {"Software": None}


def available() -> bool:
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        return False
    return True


def _pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def plot_curves(path: str, title: str, rows: list[dict[str, Any]], ylabel: str) -> None:
    """Mean learning curves with a ±1 standard-error band, one line per series."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.0, 4.2), dpi=110)
    series: dict[str, list[dict[str, Any]]] = {}
    for r in rows:
        series.setdefault(r["series"], []).append(r)
    for label, rs in series.items():
        x = [r["episode"] + 1 for r in rs]
        m = [r["mean_return_ma"] for r in rs]
        se = [r["se"] for r in rs]
        (line,) = ax.plot(x, m, label=f"{label} (n={rs[0]['runs']})", linewidth=1.4)
        ax.fill_between(x, [a - b for a, b in zip(m, se)], [a + b for a, b in zip(m, se)],
                        color=line.get_color(), alpha=0.2, linewidth=0)
    ax.set_xlabel("episode")
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, metadata=_METADATA)
    plt.close(fig)


def plot_grid(path: str, title: str, rows: list[dict[str, Any]], with_paper: bool) -> None:
    """Fig. 7(a): mean return against α, one line per γ; the paper's Table 1 beside ours."""
    plt = _pyplot()
    ncols = 2 if with_paper else 1
    fig, axes = plt.subplots(1, ncols, figsize=(5.2 * ncols, 4.0), dpi=110, squeeze=False)
    gammas = sorted({r["gamma"] for r in rows}, reverse=True)
    for g in gammas:
        rs = [r for r in rows if r["gamma"] == g]
        a = [r["alpha"] for r in rs]
        axes[0][0].errorbar(a, [r["mean_return"] for r in rs], yerr=[r["se"] for r in rs],
                            marker="o", markersize=3, capsize=2, label=f"γ = {g}")
        if with_paper:
            axes[0][1].plot(a, [r["paper"] for r in rs], marker="o", markersize=3, label=f"γ = {g}")
    axes[0][0].set_title("tbsim: " + title, fontsize=9)
    if with_paper:
        axes[0][1].set_title("Leng & Lim (2011) Table 1", fontsize=9)
    for ax in axes[0]:
        ax.set_xticks([0.001, 0.005, 0.01, 0.015, 0.02])
        ax.set_xlabel("α")
        ax.set_ylabel("average reward per episode")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, metadata=_METADATA)
    plt.close(fig)
