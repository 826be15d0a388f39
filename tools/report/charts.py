#!/usr/bin/python3
"""Charts of the rayproof report (PNG and SVG), from the data rayproof-report writes.

  charts.py DIR          draw speed_vs_accuracy, stability and error_image into DIR
  charts.py --check DIR  verify DIR holds the report's data and charts (used by CTest)

Inputs in DIR: conformance.json (records: method, precision, family, cases, false_hits,
false_misses, wrong_closest, ulp_median, ulp_p99, ulp_max, ns_per_test), stability.csv,
error_image_float.csv (and _double).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

METHODS = ["naive", "geometric", "press", "geometric_press", "certified"]
COLORS = {"naive": "#d62728", "geometric": "#1f77b4", "press": "#ff7f0e",
          "geometric_press": "#2ca02c", "certified": "#000000"}
# press and geometric_press often coincide with naive and geometric: dashed, so both stay visible
STYLES = {"naive": "-", "geometric": "-", "press": "--", "geometric_press": "--", "certified": "-"}
MARKERS = {"float": "o", "double": "s"}
FIELDS = ["method", "precision", "family", "cases", "false_hits", "false_misses",
          "wrong_closest", "ulp_median", "ulp_p99", "ulp_max", "ns_per_test"]
FLOOR = 1e-3  # where a zero is drawn on log axes (labelled "0")


def load_records(d):
    with open(os.path.join(d, "conformance.json")) as f:
        return json.load(f)


def speed_family(records):
    """The flake level used for timing: the deepest one present (most realistic brute force)."""
    flakes = sorted({r["family"] for r in records if r["family"].startswith("flake_L")})
    return flakes[-1] if flakes else records[0]["family"]


def save(fig, d, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(d, f"{name}.{ext}"), dpi=130, bbox_inches="tight")
    plt.close(fig)


def speed_vs_accuracy(d, records):
    fam = speed_family(records)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.8))
    for m in METHODS:
        for p in ("float", "double"):
            rows = [r for r in records if r["method"] == m and r["precision"] == p]
            timing = [r for r in rows if r["family"] == fam]
            if not rows or not timing:
                continue
            ns = timing[0]["ns_per_test"]
            graded = [r for r in rows if r["family"] != "degenerate"]
            flake = [r for r in rows if r["family"].startswith("flake_L")] or graded
            p99 = max(r["ulp_p99"] for r in flake)
            umax = max(r["ulp_max"] for r in flake)
            cases = sum(r["cases"] for r in graded)
            bad = sum(r["false_hits"] + r["false_misses"] + r["wrong_closest"] for r in graded)
            rate = bad / cases if cases else 0.0
            c, mk = COLORS[m], MARKERS[p]
            ax1.scatter([ns], [max(p99, FLOOR)], color=c, marker=mk, s=60, label=f"{m} {p}")
            ax1.scatter([ns], [max(umax, FLOOR)], facecolors="none", edgecolors=c, marker=mk, s=90)
            ax1.plot([ns, ns], [max(p99, FLOOR), max(umax, FLOOR)], color=c, lw=0.8, alpha=0.6)
            ax2.scatter([ns], [max(rate, 1e-8)], color=c, marker=mk, s=60, label=f"{m} {p}")
            ax2.annotate(f"{bad}", (ns, max(rate, 1e-8)), textcoords="offset points", xytext=(5, 4), fontsize=7)
    ax1.set_xlabel(f"ns per ray-sphere test ({fam}, brute force)")
    ax1.set_ylabel("t error [ULP] on the sphereflake levels\n(filled: worst level p99, hollow: max)")
    ax1.set_yscale("log")
    ax1.set_title("Speed versus accuracy")
    ax1.grid(True, which="both", alpha=0.3)
    ax2.set_xlabel(f"ns per ray-sphere test ({fam})")
    ax2.set_ylabel("misclassified / cases (all families; 1e-8 = none)")
    ax2.set_yscale("log")
    ax2.set_title("Misclassification (false hits + misses + wrong sphere)")
    ax2.grid(True, which="both", alpha=0.3)
    ax2.legend(fontsize=7, loc="best")
    save(fig, d, "speed_vs_accuracy")


def stability(d):
    path = os.path.join(d, "stability.csv")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    fig, axes = plt.subplots(2, 2, figsize=(12, 7), sharex=True)
    for col, p in enumerate(("float", "double")):
        for m in METHODS:
            rs = [r for r in rows if r["method"] == m and r["precision"] == p]
            if not rs:
                continue
            x = [0.5 * (float(r["log10_ratio_lo"]) + float(r["log10_ratio_hi"])) for r in rs]
            p99 = [max(float(r["ulp_p99"]), FLOOR) for r in rs]
            rate = [max(int(r["misclassified"]) / max(int(r["cases"]), 1), 1e-7) for r in rs]
            axes[0][col].plot(x, p99, marker="o", ms=3, color=COLORS[m], ls=STYLES[m], label=m)
            axes[1][col].plot(x, rate, marker="o", ms=3, color=COLORS[m], ls=STYLES[m], label=m)
        axes[0][col].set_title(f"far tiny spheres, {p}")
        axes[0][col].set_yscale("log")
        axes[0][col].set_ylabel("p99 t error [ULP]")
        axes[1][col].set_yscale("log")
        axes[1][col].set_ylabel("misclassified share (1e-7 = none)")
        axes[1][col].set_xlabel("log10(distance / radius)")
        for a in (axes[0][col], axes[1][col]):
            a.grid(True, which="both", alpha=0.3)
    axes[0][0].legend(fontsize=8)
    save(fig, d, "stability")


def error_image(d, precision="float"):
    path = os.path.join(d, f"error_image_{precision}.csv")
    if not os.path.exists(path):
        return False
    with open(path) as f:
        header_comment = f.readline().strip("# \n")
        rows = list(csv.DictReader(f))
    w = max(int(r["x"]) for r in rows) + 1
    h = max(int(r["y"]) for r in rows) + 1
    methods = [m for m in METHODS if f"{m}_code" in rows[0]]
    # Colour index: 0 both miss, 1..5 agree with ULP bins, 6 false hit, 7 false miss, 8 wrong sphere
    cmap = ListedColormap(["#101010", "#2b3a67", "#3e7cb1", "#5fb49c", "#c9d86a", "#f3e05a",
                           "#e41a1c", "#00c0ff", "#ff00ff"])
    fig, axes = plt.subplots(1, len(methods), figsize=(3.2 * len(methods), 3.6))
    if len(methods) == 1:
        axes = [axes]
    for ax, m in zip(axes, methods):
        img = [[0] * w for _ in range(h)]
        counts = [0, 0, 0]
        for r in rows:
            x, y = int(r["x"]), int(r["y"])
            code = int(r[f"{m}_code"])
            ulp = float(r[f"{m}_ulp"])
            if code == 1:
                v = 6
            elif code == 2:
                v = 7
            elif code == 3:
                v = 8
            elif ulp < 0:
                v = 0
            else:  # ULP bins: <=0.5, <=1, <=4, <=64, >64
                v = 1 if ulp <= 0.5 else 2 if ulp <= 1 else 3 if ulp <= 4 else 4 if ulp <= 64 else 5
            if code in (1, 2, 3):
                counts[code - 1] += 1
            img[y][x] = v
        ax.imshow(img, cmap=cmap, vmin=0, vmax=8, interpolation="nearest")
        ax.set_title(f"{m}\nFH {counts[0]}  FM {counts[1]}  WS {counts[2]}", fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    legend = [Patch(color=cmap(i / 8), label=l) for i, l in enumerate(
        ["no hit", "≤0.5 ULP", "≤1 ULP", "≤4 ULP", "≤64 ULP", ">64 ULP", "false hit", "false miss",
         "wrong sphere"])]
    fig.legend(handles=legend, loc="lower center", ncol=9, fontsize=8, frameon=False)
    fig.suptitle(f"Per-pixel error, {precision}: {header_comment}", fontsize=10)
    fig.subplots_adjust(bottom=0.14)
    save(fig, d, "error_image" if precision == "float" else f"error_image_{precision}")
    return True


def check(d):
    """Fails (exit 1) unless the data has exactly the specified fields and the charts exist."""
    errors = []
    recs = load_records(d)
    if not recs:
        errors.append("conformance.json is empty")
    for r in recs:
        if sorted(r) != sorted(FIELDS):
            errors.append(f"record fields {sorted(r)} != {sorted(FIELDS)}")
            break
    with open(os.path.join(d, "conformance.csv")) as f:
        if next(csv.reader(f)) != FIELDS:
            errors.append("conformance.csv header differs from the record fields")
    for name in ("speed_vs_accuracy", "stability", "error_image"):
        for ext in ("png", "svg"):
            p = os.path.join(d, f"{name}.{ext}")
            if not os.path.exists(p) or os.path.getsize(p) < 2000:
                errors.append(f"missing or tiny chart {p}")
    for e in errors:
        print("check:", e, file=sys.stderr)
    print(f"check: {len(recs)} records, {'OK' if not errors else 'FAILED'}")
    return 0 if not errors else 1


def main(argv):
    if len(argv) == 3 and argv[1] == "--check":
        return check(argv[2])
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    d = argv[1]
    records = load_records(d)
    speed_vs_accuracy(d, records)
    stability(d)
    error_image(d, "float")
    error_image(d, "double")
    print(f"charts written to {os.path.abspath(d)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
