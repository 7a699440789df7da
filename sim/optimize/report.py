"""What an optimisation leaves: the parameter file (a KickSpec) and the convergence plot."""
from __future__ import annotations

from pathlib import Path

from configs import dump
from configs.kick_schema import KickSpec
from sim.optimize.objective import UNITS


def write_params(kick: KickSpec, path: Path, summary: dict) -> None:
    """Write `kick` as a YAML KickSpec (what `kick --params`, `bench kick --params` and
    `match --params` load), headed by a comment saying where it came from."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    where = ("table1" if summary["inward_deg"] == 0
             else f"table1_by_direction at inward_deg {summary['inward_deg']:g}")
    header = (f"# Written by run_agent.py optimize kick --objective {summary['objective']} "
              f"--direction {summary['direction_deg']:g} --seed {summary['seed']} "
              f"(budget {summary['budget']}).\n"
              f"# The optimised Table 1 is {where} ({summary['foot']} foot); objective "
              f"({UNITS[summary['objective']]}):\n"
              f"# hand-tuned {summary['initial_objective']:.4g}, optimised "
              f"{summary['best_objective']:.4g} (selected: {summary['best_source']}).\n")
    dump(kick, path, header)


def plot_convergence(history: list[dict], baseline: float | None, objective: str,
                     path: Path) -> None:
    """Every candidate's objective per generation, the best so far and the hand-tuned one."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for record in history:
        ax.scatter([record["generation"]] * len(record["objectives"]), record["objectives"],
                   s=10, color="tab:blue", alpha=0.5)
    generations = [r["generation"] for r in history]
    ax.plot(generations, [r["best_objective_so_far"] for r in history], color="tab:red",
            label="best so far")
    if baseline is not None:
        ax.axhline(baseline, color="grey", ls="--", label="hand-tuned")
    ax.set_xlabel("generation")
    ax.set_ylabel(UNITS[objective])
    ax.set_title(f"CMA-ES on Table 1: {objective}")
    ax.legend()
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)
