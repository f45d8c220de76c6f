#!/usr/bin/python3
"""Draws one column of a pushbelt CSV table over another into a PNG, one line per group.

Usage: plot_csv.py TABLE.csv OUT.png --x COL --y COL [--group COL1,COL2] [--title TEXT]

`pushbelt reduced ... --plot OUT.png` runs this with /usr/bin/python3, the interpreter that Debian's
python3-matplotlib belongs to. Exit status: 0 drawn, 2 bad arguments or table, 3 no matplotlib.
"""
import argparse
import csv
import sys


def fail(message, status):
    print("plot_csv.py: " + message, file=sys.stderr)
    sys.exit(status)


def read_table(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail("cannot read %s: %s" % (path, e), 2)
    if not rows:
        fail("%s has no rows" % path, 2)
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("table")
    parser.add_argument("png")
    parser.add_argument("--x", required=True)
    parser.add_argument("--y", required=True)
    parser.add_argument("--group", default="")
    parser.add_argument("--title", default="")
    args = parser.parse_args()

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail("matplotlib is not available for %s (%s); on Debian: apt-get install python3-matplotlib" % (sys.executable, e), 3)

    rows = read_table(args.table)
    groups = [g for g in args.group.split(",") if g]
    for col in [args.x, args.y] + groups:
        if col not in rows[0]:
            fail("%s has no column '%s' (columns: %s)" % (args.table, col, ", ".join(rows[0].keys())), 2)

    # One line per distinct combination of the group columns, in the order they first appear.
    lines = {}
    for r in rows:
        key = tuple(r[g] for g in groups)
        xs, ys = lines.setdefault(key, ([], []))
        xs.append(float(r[args.x]))
        ys.append(float(r[args.y]))

    # With two or more group columns: colour by the first (the ratio), line style by the last
    # (the swept parameter), as the thesis's figures show them.
    styles = ["-", "--", "-.", ":"]
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    first = list(dict.fromkeys(k[0] for k in lines)) if groups else []
    last = list(dict.fromkeys(k[-1] for k in lines)) if len(groups) > 1 else []
    fig, ax = plt.subplots(figsize=(7, 5))
    for i, (key, (xs, ys)) in enumerate(lines.items()):
        label = ", ".join("%s %s" % (g, v) for g, v in zip(groups, key)) or None
        if len(groups) > 1:
            colour = colours[first.index(key[0]) % len(colours)]
            style = styles[last.index(key[-1]) % len(styles)]
        else:
            colour = colours[i % len(colours)]
            style = styles[i % len(styles)] if groups else "-"
        ax.plot(xs, ys, style, color=colour, label=label)
    ax.set_xlabel(args.x)
    ax.set_ylabel(args.y)
    if args.title:
        ax.set_title(args.title)
    ax.grid(True, alpha=0.3)
    if groups:
        ax.legend(fontsize="small")
    fig.tight_layout()
    try:
        fig.savefig(args.png, dpi=120)
    except OSError as e:
        fail("cannot write %s: %s" % (args.png, e), 2)


if __name__ == "__main__":
    main()
