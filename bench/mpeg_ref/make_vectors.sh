#!/bin/bash
# Makes the reference streams of tests/mpeg/ref_streams/ with the MPEG-4 AFX reference software (openFAMC
# built as docs/mpeg_reference.md describes, its decoder instrumented to write NAME_dec.f32 and
# NAME_trace.txt).
# usage: make_vectors.sh REF_BIN_DIR DATA_DIR OUT_DIR
#   REF_BIN_DIR holds FAMCEncoder and FAMCDecoder; DATA_DIR holds the unpacked shared sequences
#   (build/data: pcow/, chicken/ ...). Each vector gets NAME.mp4 (the stream), NAME_key.wrl (the key
#   frame the reference encoder saved; NAME_key.wrl.xz for a whole mesh), NAME_ref.f32.xz (the
#   reference decoder's float32 output, xz), NAME_ref_trace.txt.xz (its syntax trace, xz) and NAME.txt
#   (how it was made).
set -euo pipefail
bin=$(realpath "$1"); data=$(realpath "$2"); out=$(realpath "$3")
here=$(dirname "$(realpath "$0")")
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

# encode NAME FRAMES_DIR VERTICES K QAT QCOORD SNR_L "FIRST:COUNT ..." [TRANSFORM]: one AU per FIRST:COUNT, all
# predicted from frame 0 (the reference encoder's own multi-segment mode crashes: docs/mpeg_reference.md);
# VERTICES 0 keeps the whole mesh
encode() {
  local name=$1 frames=$2 verts=$3 k=$4 qat=$5 qcoord=$6 snr=$7 aus=$8 transform=${9:-1}  # 1 DCT, 0 lifting
  local dir=$work/$name; mkdir -p "$dir"; : > "$dir/$name.mp4"
  local au=0
  for span in $aus; do
    local first=${span%:*} count=${span#*:}
    local part=(); [ "$k" -gt 1 ] && part=(--partition "$k" "$dir/au${au}_partition.txt")
    python3 "$here/frames_to_vrml.py" "$data/$frames" "$dir/au$au.wrl" --key 0 --first "$first" --count "$count" \
      --vertices "$verts" "${part[@]}"
    local rmse=0; [ "$k" -gt 1 ] && rmse=-1
    (cd "$dir" && "$bin/FAMCEncoder" "au$au" -1 "$transform" $rmse 0.05 "$qat" "$qcoord" 8 8 8 0 1 1 -1 3 1 "$snr" "$snr" 1 stat.txt > "au$au.log" 2>&1)
    cat "$dir/au$au.mp4" >> "$dir/$name.mp4"
    au=$((au + 1))
  done
  cp "$dir/au0FF.wrl" "$dir/${name}FF.wrl"
  (cd "$dir" && "$bin/FAMCDecoder" "$name" 0 > dec.log 2>&1)
  cp "$dir/$name.mp4" "$out/$name.mp4"
  # the key frame without the encoder's "Produced by ... <time> <date>" comment, so that the corpus
  # regenerates byte for byte; xz for a whole mesh (a quarter of a megabyte of text)
  if [ "$verts" -eq 0 ]; then
    grep -v '^# Produced by' "$dir/${name}FF.wrl" | xz -9e -c > "$out/${name}_key.wrl.xz"
  else
    grep -v '^# Produced by' "$dir/${name}FF.wrl" > "$out/${name}_key.wrl"
  fi
  xz -9e -c "$dir/${name}_dec.f32" > "$out/${name}_ref.f32.xz"
  xz -9e -c "$dir/${name}_trace.txt" > "$out/${name}_ref_trace.txt.xz"
  local mesh="cut of $verts vertices"; [ "$verts" -eq 0 ] && mesh="whole mesh"
  printf 'sequence %s, %s, K %s, qAT %s, qCoord %s, SNR layers %s, access units (first:count) %s, transform %s\n' \
    "$frames" "$mesh" "$k" "$qat" "$qcoord" "$snr" "$aus" "$transform" > "$out/$name.txt"
  echo "$name: $(stat -c %s "$out/$name.mp4") bytes"
}

encode cow_k1_q8     pcow    200 1 12  8 1 "0:20"
encode cow_k4_q10    pcow    200 4 12 10 1 "0:24"
encode chicken_k3_3au chicken/chickenCrossing 200 3 10 12 1 "0:8 8:8 16:8"
encode dance_k1_snr3 dance/pdance 200 1 12 10 3 "0:21"
encode cow_k2_lifting pcow 200 2 12 10 1 "0:10 10:10" 0
encode horse_gallop_k2_2au horse-gallop/horse-gallop 200 2 12 10 1 "0:10 10:10"
encode horse_collapse_k1_snr2 horse-collapse/horse-collapse 200 1 12 11 2 "0:24"
encode chicken_full_k1 chicken/chickenCrossing 0 1 10 8 1 "0:2"
