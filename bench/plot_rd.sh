#!/usr/bin/env bash
# Plots the RD points that bench/rd_eval prints: one PNG per sequence, rate (bpvf) against KG error,
# both axes logarithmic, with gnuplot (Debian package gnuplot-nox or gnuplot).
#
#   build-rd/bench/rd_eval | tee rd_eval.txt
#   bash bench/plot_rd.sh rd_eval.txt docs/rd
#
# Curves: famc with its default settings (K chosen by rate; segments over P frames, as the MPEG anchors
# count, thick, and the whole stream over all frames, dotted), famc at fixed K and fixed K without
# RDOQ (thin), the target-quality points, Draco per frame (frame's own box), meshoptimizer+zstd per
# frame, and the MPEG reference anchors K1 and K16 (dashed). The vertical lines mark KG 0.1 % and
# 0.03 %.
set -euo pipefail
input=${1:?usage: plot_rd.sh RD_EVAL_OUTPUT OUTPUT_DIR}
outdir=${2:?usage: plot_rd.sh RD_EVAL_OUTPUT OUTPUT_DIR}
command -v gnuplot >/dev/null || { echo "plot_rd.sh: gnuplot not found (apt-get install gnuplot-nox)" >&2; exit 1; }
mkdir -p "$outdir"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The RD point rows: | sequence | codec | config | param | bpvf | stream bpvf | KG % | ...
awk -F'|' -v dir="$work" '
  function trim(s) { gsub(/^[ \t]+|[ \t]+$/, "", s); return s }
  NF > 9 {
    seq = trim($2); codec = trim($3); config = trim($4); param = trim($5)
    bpvf = trim($6); stream = trim($7); kg = trim($8)
    if (codec != "famc" && codec != "draco" && codec != "meshopt+zstd" && codec != "mpeg-ref") next
    if (kg == "-" || bpvf == "-") next
    key = codec "_" config; gsub(/[^A-Za-z0-9+_-]/, "_", key)
    print kg, bpvf, param >> (dir "/" seq "__" key ".dat")
    if (codec == "famc" && stream != "-") print kg, stream, param >> (dir "/" seq "__" key "_whole.dat")
    seqs[seq] = 1
  }
  END { for (s in seqs) print s > (dir "/sequences") }
' "$input"
[ -s "$work/sequences" ] || { echo "plot_rd.sh: no RD rows found in $input" >&2; exit 1; }

for seq in $(sort "$work/sequences"); do
  plots=()
  add() {  # file title style
    [ -s "$work/$1" ] && plots+=("'$work/$1' using 1:2 title '$2' $3")
    return 0
  }
  add "${seq}__famc_default.dat" "famc default (segments / P frames)" "with linespoints lw 3 pt 7 ps 0.8 lc rgb '#000080'"
  add "${seq}__famc_default_whole.dat" "famc default (whole stream / all frames)" \
      "with linespoints lw 2 dt 3 pt 6 ps 0.8 lc rgb '#000080'"
  colors=("#1f77b4" "#2ca02c" "#9467bd" "#17becf")
  i=0
  for f in $(cd "$work" && ls "${seq}"__famc_K*.dat 2>/dev/null | grep -v _whole | sort -V); do
    name=${f#"${seq}__famc_"}
    name=${name%.dat}
    style="lw 1 pt 7 ps 0.5"
    case $name in *rounding*) style="lw 1 dt 4 pt 1 ps 0.5";; esac
    add "$f" "famc $name" "with linespoints $style lc rgb '${colors[$((i % 4))]}'"
    i=$((i + 1))
  done
  add "${seq}__famc_target.dat" "famc --kg target points" "with points pt 3 ps 1.5 lc rgb '#e377c2'"
  add "${seq}__draco_cl10_frame-box.dat" "Draco per frame, cl 10" "with linespoints lw 2 pt 5 ps 0.8 lc rgb '#d62728'"
  add "${seq}__meshopt+zstd_zstd19_seq-box.dat" "meshopt + zstd -19 per frame" \
      "with linespoints lw 2 pt 9 ps 0.9 lc rgb '#ff7f0e'"
  add "${seq}__mpeg-ref_K1.dat" "MPEG reference K1 (anchors)" "with linespoints lw 2 dt 2 pt 4 ps 0.8 lc rgb '#555555'"
  add "${seq}__mpeg-ref_K16.dat" "MPEG reference K16 (anchors)" "with linespoints lw 2 dt 2 pt 8 ps 0.8 lc rgb '#000000'"
  joined=$(IFS=,; echo "${plots[*]}")
  # KG axis from 5 % (per-frame points above are off the interesting range) down to just below the
  # smallest KG of the sequence; it decreases to the right, so better quality is to the right.
  kg_min=$(cat "$work/${seq}"__*.dat | awk 'NR == 1 || $1 < m { m = $1 } END { print m * 0.7 }')
  gnuplot <<EOF
set terminal pngcairo size 860,760 enhanced font "DejaVu Sans,11"
set output "$outdir/$seq.png"
set title "$seq: rate against KG error"
set logscale xy
set xlabel "KG error (%)"
set ylabel "bits per vertex per frame"
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set key below maxrows 4 Left reverse samplen 3 font ",10"
set xrange [5:$kg_min]
set arrow from 0.1, graph 0 to 0.1, graph 1 nohead dt 4 lc rgb "#888888"
set arrow from 0.03, graph 0 to 0.03, graph 1 nohead dt 4 lc rgb "#888888"
set format x "%g"
set format y "%g"
plot $joined
EOF
  echo "plot_rd.sh: wrote $outdir/$seq.png"
done
