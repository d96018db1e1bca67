#!/usr/bin/env bash
# The table of docs/cycles.md ("Cycles per frame of the shared sequences"): each of the five shared
# sequences encoded at Q 8 and Q 12 with famc encode's defaults, then famc cycles in every named
# configuration. Prints a Markdown table: per sequence and Q the stream's size, and per configuration
# the mean cycles per P frame (the slowest segment's in brackets when it differs by more than 1 %) and
# the I mesh frame's cycles. The estimates are the RTL's counts exactly (ctest -L cycles).
#
#   bash bench/cycles_table.sh [BUILD_DIR]     (default build; needs ../shared/data and jq)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
famc=$build/cmodel/cli/famc
data=../shared/data
work=$build/cycles_table
[ -x "$famc" ] || { echo "cycles_table: $famc not built" >&2; exit 1; }
mkdir -p "$work"
configs=(standard minimal lanes32 bypass1 bypass2 fast)

frames_dir() {  # unpacks NAME once, prints the folder holding the most .obj files (its frames)
  local name=$1
  if [ ! -d "$work/$name" ]; then
    mkdir -p "$work/$name"
    tar -xJf "$data/$name/$name.tar.xz" -C "$work/$name"
  fi
  find "$work/$name" -name '*.obj' -printf '%h\n' | sort | uniq -c | sort -rn | awk 'NR == 1 {print $2}'
}

printf '| sequence | V | frames | Q | bytes |'
for c in "${configs[@]}"; do printf ' %s |' "$c"; done
printf '\n|---|---:|---:|---:|---:|'
for c in "${configs[@]}"; do printf -- '---:|'; done
printf '\n'
for name in chicken cow dance horse-gallop horse-collapse; do
  [ -f "$data/$name/$name.tar.xz" ] || { echo "| $name | absent |" ; continue; }
  dir=$(frames_dir "$name")
  for q in 8 12; do
    s=$work/${name}_q$q.famc
    [ -f "$s" ] || "$famc" encode "$dir" -o "$s" --bits "$q" --quiet >/dev/null
    row=""
    v="" f="" bytes=$(stat -c %s "$s")
    for c in "${configs[@]}"; do
      j=$work/${name}_q${q}_$c.json
      "$famc" cycles "$s" --config "$c" --json >"$j"
      v=$(jq -r .stream.vertices "$j")
      f=$(jq -r '.stream.p_frames + 1' "$j")
      cell=$(jq -r '.p_frame_cycles as $p
        | ([.phases[] | select(.name == "header" or .name == "imesh" or .name == "skinning") | .cycles] | add) as $i
        | "\($p.mean | round)" + (if $p.slowest_segment > 1.01 * $p.mean then " (\($p.slowest_segment | round))" else "" end)
          + " / I \($i)"' "$j")
      row+=" $cell |"
    done
    printf '| %s | %s | %s | %s | %s |%s\n' "$name" "$v" "$f" "$q" "$bytes" "$row"
  done
done
