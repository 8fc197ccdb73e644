#!/usr/bin/env python3
"""An analyst's campaign: fly examples/montecarlo-regular.json from Python and plot each law's
settling time against its initial error angle phi0, with the campaign's convergence statement.

    PYTHONPATH=build/python python3 examples/python/campaign.py [--runs N] [--out campaign.png]

The runs come back as numpy columns (the CSV's), the summary as the --json record; nothing is
parsed from text. Needs python3-matplotlib (scripts/install-deps installs it).
"""
import argparse
import math
import os
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")  # a file, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import etalon  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--campaign", default=os.path.join(HERE, "..", "montecarlo-regular.json"),
                        help="campaign file (default: examples/montecarlo-regular.json)")
    parser.add_argument("--runs", type=int, default=1000, help="runs per law (1 to 100000; default 1000)")
    parser.add_argument("--threads", type=int, default=None, help="threads (default: the hardware's)")
    parser.add_argument("--out", default="campaign.png", help="the PNG to write (default campaign.png)")
    args = parser.parse_args()
    if not 1 <= args.runs <= 100_000:
        parser.error(f"--runs {args.runs} is outside 1 to 100000")
    if os.path.abspath(args.out) == os.path.abspath(args.campaign):
        parser.error("--out is the campaign file")
    if not args.out.lower().endswith(".png"):
        parser.error(f"--out {args.out!r} is not a .png file")

    flown = etalon.montecarlo(args.campaign, runs=args.runs, threads=args.threads,
                              progress=lambda k, n: print(f"\r{k}/{n} runs", end="", file=sys.stderr))
    print(file=sys.stderr)
    summary, runs = flown["summary"], flown["runs"]

    laws = summary["laws"]
    cols = min(2, len(laws))
    rows = math.ceil(len(laws) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.0 * cols, 4.6 * rows), sharex=True, sharey=True, squeeze=False)
    for ax in axes.flat[len(laws):]:
        ax.set_visible(False)
    for ax, law in zip(axes.flat, laws):
        mine = runs["law"] == law["law"]
        converged = mine & (runs["outcome"] == "converged")
        others = mine & ~converged
        ax.scatter(runs["phi0_deg"][converged], runs["settling_time"][converged], s=3, alpha=0.5, label="converged")
        if np.any(others):
            ax.scatter(runs["phi0_deg"][others], np.nan_to_num(runs["settling_time"][others], posinf=0),
                       s=8, color="red", marker="x", label="not converged")
        ax.set_title(f"{law['law']}  {law['equations']}\n" + textwrap.fill(law["statement"], 70), fontsize=8)
        ax.set_xlim(0, 180)
        ax.legend(loc="lower right", fontsize=7)
    for ax in axes[-1]:
        ax.set_xlabel("initial error phi0 (deg)")
    for ax in axes[:, 0]:
        ax.set_ylabel(f"settling time to {summary['criteria']['settle_deg']} deg (s)")
    fig.suptitle(f"{os.path.basename(args.campaign)}: {summary['runs']} runs per law, seed {summary['seed']}")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")
    for law in laws:
        print(f"{law['law']:<20} {law['converged']}/{law['runs']} converged; {law['statement']}")


if __name__ == "__main__":
    main()
