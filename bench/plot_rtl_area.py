#!/usr/bin/python3
"""The area / throughput trade-off of the famc RTL's configurations (docs/rtl.md, "Synthesis"):
LUTs and DSP48s of famc_dec_fixed (scripts/synth --top-only --config NAME --out DIR) against the
demo stream's cycles (famc cycles --config NAME --json).

  /usr/bin/python3 bench/plot_rtl_area.py OUT.png NAME=SYNTH_DIR/report.md:CYCLES_JSON ...
"""
import json
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def synth_row(report):
    for line in open(report):
        if line.startswith("| famc_dec_fixed |"):
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            return {"luts": int(cells[1]), "ffs": int(cells[3]), "dsps": int(cells[4])}
    sys.exit(f"plot_rtl_area: no famc_dec_fixed row in {report}")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    points = []
    for arg in sys.argv[2:]:
        m = re.fullmatch(r"([^=]+)=([^:]+):(.+)", arg)
        if not m:
            sys.exit(f"plot_rtl_area: {arg}: give NAME=REPORT.md:CYCLES.json")
        name, report, cycles_json = m.groups()
        row = synth_row(report)
        cycles = json.load(open(cycles_json))["cycles"]
        points.append((name, cycles, row))
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    for name, cycles, row in points:
        ax.scatter(row["luts"], cycles / 1e6, s=30 + row["dsps"], color="tab:blue")
        ax.annotate(f"{name}\n{row['dsps']} DSP48", (row["luts"], cycles / 1e6), textcoords="offset points",
                    xytext=(6, 4), fontsize=8)
    ax.set_xlabel("LUT6 of famc_dec_fixed (yosys synth_xilinx, memories as black boxes)")
    ax.set_ylabel("demo stream: million cycles")
    ax.set_title("famc RTL: area against cycles (chicken excerpt, Q 8)")
    ax.margins(0.15)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=120)


if __name__ == "__main__":
    main()
