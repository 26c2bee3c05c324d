#!/usr/bin/env python3
"""bench/plot_bench.py — the benchmark's plots (matplotlib, Debian's python3-matplotlib), drawn
from run_bench.py's results.json into PNG files beside it:

  error_vs_time_SCENE.png   per scene: RMSE against the ground truth (y) over ms/frame (x), one
                            point per implementation and setting
  error_vs_time.png         the same for every scene, one panel each
  scaling_resolution.png    ms/frame against pixels (256² … 2048²), one line per implementation
  scaling_triangles.png     ms/frame against triangles per frame (1k … 1M)

  plot_bench.py RESULTS.json      prints the path of every PNG written
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MARKERS = "osD^v<>pP*Xh"


def impl_style(names):
    cmap = plt.get_cmap("tab10")
    return {n: (cmap(i % 10), MARKERS[i % len(MARKERS)]) for i, n in enumerate(names)}


def error_panel(ax, scene, data, style, truth_note=True):
    for name, r in data["results"].items():
        e = r.get("error", {}).get("rmse_255")
        if e is None:
            continue
        color, marker = style[name]
        ax.scatter([r["median_ms"]], [e], color=color, marker=marker, s=50, label=name, zorder=3)
    t = data.get("truth")
    if t and truth_note:
        ax.axhline(t["rmse_8bit_floor_255"], color="grey", lw=0.8, ls="--", zorder=1,
                   label="8-bit floor")
    ax.set_xscale("log")
    ax.set_xlabel("ms/frame (median, log)")
    ax.set_ylabel("RMSE vs ground truth (1/255)")
    ax.set_title(scene, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    path = sys.argv[1]
    with open(path) as f:
        res = json.load(f)
    out_dir = os.path.dirname(os.path.abspath(path))
    names = []
    for data in res["scenes"].values():
        for n in data["results"]:
            if n not in names:
                names.append(n)
    style = impl_style(names)
    written = []
    meta = res["meta"]
    timing = f"timing {meta['size']}², error {meta.get('truth_size')}²"

    scenes = [(s, d) for s, d in res["scenes"].items()
              if any("error" in r for r in d["results"].values())]
    for scene, data in scenes:
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        error_panel(ax, f"{scene} — {timing}", data, style)
        ax.legend(fontsize=7, loc="best")
        fig.tight_layout()
        p = os.path.join(out_dir, f"error_vs_time_{scene}.png")
        fig.savefig(p, dpi=110)
        plt.close(fig)
        written.append(p)
    if scenes:
        cols = 3
        rows = math.ceil(len(scenes) / cols)
        fig, axes = plt.subplots(rows, cols, figsize=(5 * cols, 3.8 * rows), squeeze=False)
        for ax, (scene, data) in zip(axes.flat, scenes):
            error_panel(ax, scene, data, style)
        for ax in list(axes.flat)[len(scenes):]:
            ax.axis("off")
        handles, labels = [], []
        for ax in axes.flat:
            for h, l in zip(*ax.get_legend_handles_labels()):
                if l not in labels:
                    handles.append(h)
                    labels.append(l)
        fig.legend(handles, labels, loc="lower center", ncol=min(len(labels), 8), fontsize=8)
        fig.suptitle(f"Error against the ground truth over time per frame ({timing})")
        fig.tight_layout(rect=(0, 0.05, 1, 0.97))
        p = os.path.join(out_dir, "error_vs_time.png")
        fig.savefig(p, dpi=100)
        plt.close(fig)
        written.append(p)

    sc = res.get("scaling") or {}
    for kind, xlabel, fname in (("resolution", "pixels per frame", "scaling_resolution.png"),
                                ("triangles", "triangles per frame", "scaling_triangles.png")):
        ser = sc.get(kind)
        if not ser or not ser.get("points"):
            continue
        sty = impl_style(list(ser["points"]))
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        for name, pts in ser["points"].items():
            key = (lambda p: p["size"] ** 2) if kind == "resolution" else (lambda p: p["triangles_per_frame"])
            pts = sorted(pts, key=key)
            color, marker = sty[name]
            ax.plot([key(p) for p in pts], [p["median_ms"] for p in pts], marker=marker, color=color,
                    label=name)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(xlabel + " (log)")
        ax.set_ylabel("ms/frame (median, log)")
        title = (f"Time against resolution — {ser['scene']}" if kind == "resolution"
                 else f"Time against triangle count — {ser['size']}² grids")
        ax.set_title(title)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        p = os.path.join(out_dir, fname)
        fig.savefig(p, dpi=110)
        plt.close(fig)
        written.append(p)
    for p in written:
        print(p)


if __name__ == "__main__":
    main()
