#!/usr/bin/python3
"""Draws the figures of `flexarm report` from DIR/figures.json and the CSV files in DIR/data into
DIR/figures/<id>.png and .svg. Only drawing happens here: what to show, the data and the units
are decided by the report (tools/report/)."""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402

STYLES = {
    "line": dict(linestyle="-", linewidth=1.2),
    "dashed": dict(linestyle="--", linewidth=1.2),
    "dotted": dict(linestyle=":", linewidth=1.2),
    "steps": dict(linestyle="-", linewidth=1.2, drawstyle="steps-post"),
    "squares": dict(linestyle="none", marker="s", markersize=6, markerfacecolor="none", color="black"),
    "crosses": dict(linestyle="none", marker="x", markersize=7, color="tab:red"),
}


def number(text):
    try:
        return float(text)
    except ValueError:
        return math.nan


def read_table(folder, name, cache={}):
    path = os.path.join(folder, "data", name)
    if path not in cache:
        with open(path, newline="") as f:
            rows = [r for r in csv.reader(line for line in f if not line.startswith("#"))]
        header, body = rows[0], rows[1:]
        ok = header.index("status") if "status" in header else None
        body = [r for r in body if ok is None or r[ok] == "ok"]
        cache[path] = {h: [number(r[i]) for r in body] for i, h in enumerate(header)}
    return cache[path]


def series_values(folder, s):
    t = read_table(folder, s["data"])
    x, y = t[s["x"]], t[s["y"]]
    keep = range(len(x))
    if "where" in s:
        w = t[s["where"]["column"]]
        keep = [i for i in keep if abs(w[i] - s["where"]["value"]) <= 1e-12 * max(1.0, abs(s["where"]["value"]))]
    return [x[i] * s["xScale"] for i in keep], [y[i] * s["yScale"] for i in keep]


def draw_panel(ax, folder, panel):
    for s in panel["series"]:
        x, y = series_values(folder, s)
        if s["style"] == "vlines":
            for i, xv in enumerate(x):
                ax.axvline(xv, color="grey", linestyle=":", linewidth=0.9, label=s["label"] if i == 0 else None)
            continue
        pairs = [(a, b) for a, b in zip(x, y) if math.isfinite(a) and math.isfinite(b) and (not panel["logY"] or b > 0)]
        if not pairs:
            continue
        ax.plot([p[0] for p in pairs], [p[1] for p in pairs], label=s["label"], **STYLES.get(s["style"], {}))
    if panel["logX"]:
        ax.set_xscale("log")
    if panel["logY"]:
        ax.set_yscale("log")
    if panel.get("xMax"):
        ax.set_xlim(right=panel["xMax"], left=0 if not panel["logX"] else None)
    ax.set_title(panel["title"], fontsize=9)
    ax.set_xlabel(panel["xLabel"], fontsize=8)
    ax.set_ylabel(panel["yLabel"], fontsize=8)
    ax.tick_params(labelsize=7)
    ax.grid(True, alpha=0.3)
    if any(s["label"] for s in panel["series"]):
        ax.legend(fontsize=6)


def draw_map(fig, ax, folder, m):
    t = read_table(folder, m["data"])
    xs = sorted(set(v for v in t[m["x"]] if math.isfinite(v)))
    ys = sorted(set(v for v in t[m["y"]] if math.isfinite(v)))
    z = [[math.nan] * len(xs) for _ in ys]
    for xv, yv, zv in zip(t[m["x"]], t[m["y"]], t[m["z"]]):
        if math.isfinite(xv) and math.isfinite(yv):
            z[ys.index(yv)][xs.index(xv)] = zv * m["zScale"]
    X = [v * m["xScale"] for v in xs]
    Y = [v * m["yScale"] for v in ys]
    finite = [v for row in z for v in row if math.isfinite(v)]
    if len(finite) >= 2 and min(finite) < max(finite):
        filled = ax.contourf(X, Y, z, levels=14, cmap="viridis")
        lines = ax.contour(X, Y, z, levels=filled.levels[::2], colors="white", linewidths=0.6)
        ax.clabel(lines, fontsize=6, fmt="%.3g")
        fig.colorbar(filled, ax=ax).set_label(m["zLabel"], fontsize=8)
    else:
        ax.text(0.5, 0.5, "constant: %s" % (finite[0] if finite else "no data"), transform=ax.transAxes, ha="center")
    for mark in m["marks"]:
        ax.plot([mark["x"]], [mark["y"]], marker="o", color="red", markersize=5)
        ax.annotate(mark["label"], (mark["x"], mark["y"]), textcoords="offset points", xytext=(4, 4), fontsize=7, color="red")
    if m["logY"]:
        ax.set_yscale("log")
    ax.set_xlabel(m["xLabel"], fontsize=8)
    ax.set_ylabel(m["yLabel"], fontsize=8)
    ax.set_title(m["zLabel"], fontsize=9)
    ax.tick_params(labelsize=7)


def draw(folder, figure):
    items = figure["panels"] or figure["maps"]
    columns = max(1, min(figure["columns"], len(items)))
    rows = math.ceil(len(items) / columns)
    fig, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 3.2 * rows), squeeze=False)
    for i, item in enumerate(items):
        ax = axes[i // columns][i % columns]
        if figure["panels"]:
            draw_panel(ax, folder, item)
        else:
            draw_map(fig, ax, folder, item)
    for j in range(len(items), rows * columns):
        axes[j // columns][j % columns].axis("off")
    fig.suptitle(figure["title"], fontsize=11)
    fig.tight_layout()
    for extension in ("png", "svg"):
        fig.savefig(os.path.join(folder, "figures", figure["id"] + "." + extension), dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_report.py REPORT_DIR")
    folder = sys.argv[1]
    with open(os.path.join(folder, "figures.json")) as f:
        manifest = json.load(f)
    os.makedirs(os.path.join(folder, "figures"), exist_ok=True)
    for figure in manifest["figures"]:
        draw(folder, figure)


if __name__ == "__main__":
    main()
