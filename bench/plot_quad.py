#!/usr/bin/python3
"""Plot areal_quad_bench's results: RMSE against time per quad (median by default), log-log.

One panel per scene x texture, one curve per method family (areal over delta, N x N
supersampling over N, OpenImageIO trilinear then anisotropic 4/16/32); areal's exact mode
has no error against itself (it is the reference), so it is drawn as a vertical line at its
time.

Usage: /usr/bin/python3 bench/plot_quad.py [CSV] [PNG] [TIME]
  defaults: docs/bench/quad_results.csv -> docs/bench/quad_error_vs_time.png, median_ns
  TIME: the CSV's time column, median_ns, mean_ns, p99_ns, max_ns or pass_mean_ns (a frame
  costs the mean: mean_ns or pass_mean_ns, the pass timed as a whole)
(Debian's matplotlib is for /usr/bin/python3; see /work/shared/DEBIAN-NOTES.md.)
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STYLE = {
    "areal": dict(color="tab:blue", marker="o", label="areal (delta)"),
    "areal-cover": dict(color="tab:purple", marker="x", label="areal, cover only (delta)"),
    "areal-balanced": dict(color="tab:cyan", marker="+",
                           label="areal, cover only, balanced fragments (delta)"),
    "supersample": dict(color="tab:orange", marker="s", label="NxN supersampling (N)"),
    "oiio": dict(color="tab:green", marker="^", label="OIIO TextureSystem"),
}


def annotation(family, param):
    if family in ("areal", "areal-cover", "areal-balanced"):
        return f"{param:g}"
    if family == "supersample":
        return f"{int(param)}"
    return "tri" if param == 0 else f"a{int(param)}"


def main():
    csv_path = sys.argv[1] if len(sys.argv) > 1 else "docs/bench/quad_results.csv"
    png_path = sys.argv[2] if len(sys.argv) > 2 else "docs/bench/quad_error_vs_time.png"
    time_col = sys.argv[3] if len(sys.argv) > 3 else "median_ns"
    with open(csv_path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_quad.py: {csv_path} has no rows")
    if time_col not in rows[0]:
        sys.exit(f"plot_quad.py: {csv_path} has no column {time_col!r}")

    combos = []
    for r in rows:
        key = (r["scene"], r["texture"])
        if key not in combos:
            combos.append(key)
    scenes = sorted({s for s, _ in combos}, key=[s for s, _ in combos].index)
    textures = sorted({t for _, t in combos}, key=[t for _, t in combos].index)

    fig, axes = plt.subplots(len(scenes), len(textures), figsize=(5 * len(textures),
                             4.2 * len(scenes)), squeeze=False)
    for si, scene in enumerate(scenes):
        for ti, texture in enumerate(textures):
            ax = axes[si][ti]
            mine = [r for r in rows if r["scene"] == scene and r["texture"] == texture]
            for family, style in STYLE.items():
                # The CSV's order is the sweep's (delta falling, N rising, tri then aniso).
                pts = [r for r in mine if r["family"] == family]
                xs = [max(float(r[time_col]), 1.0) for r in pts]
                ys = [max(float(r["rmse"]), 1e-12) for r in pts]
                ax.plot(xs, ys, linestyle="-", markersize=5, **style)
                for r, x, y in zip(pts, xs, ys):
                    ax.annotate(annotation(family, float(r["param"])), (x, y), fontsize=7,
                                textcoords="offset points", xytext=(3, 3))
            for r in mine:
                if r["family"] == "exact":
                    ax.axvline(float(r[time_col]), color="tab:blue", linestyle=":",
                               label="areal exact (reference)")
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_title(f"{scene} x {texture}")
            ax.set_xlabel(f"{time_col.replace('_ns', '').replace('_', ' ')} ns per quad (one thread)")
            ax.set_ylabel("RMSE vs exact (RGB)")
            ax.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, frameon=False)
    fig.suptitle("areal quad integral: error against time (lower left is better)")
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    fig.savefig(png_path, dpi=110)
    print(f"wrote {png_path}")


if __name__ == "__main__":
    main()
