#!/bin/bash
# Builds the MPEG-4 AFX reference software's FAMC encoder and decoder (github.com/RufaelDev/openFAMC)
# with g++ on Linux, outside famc: docs/mpeg_reference.md, "Rebuilding the reference".
# usage: build_reference.sh OPENFAMC_SOURCE_DIR BUILD_DIR
#   OPENFAMC_SOURCE_DIR: an unpacked openFAMC tree (it is patched in place: a copy is best)
#   BUILD_DIR: receives FAMCEncoder and FAMCDecoder (the decoder also writes NAME_dec.f32, its float
#   output, and NAME_trace.txt, its syntax trace)
set -euo pipefail
src=$(realpath "$1"); mkdir -p "$2"; out=$(realpath "$2")
here=$(dirname "$(realpath "$0")")
# 1. the source fixes: two-phase lookup in ContextModels.h, inline explicit specialisations in cabac.h;
#    then the instrumentation: the decoded coordinates as raw float32 (NAME_dec.f32) and a syntax
#    trace in famc's format (NAME_trace.txt)
(cd "$src" && patch -p1 --forward < "$here/openfamc-gcc12.patch" && patch -p1 --forward < "$here/openfamc-instrument.patch")
# 2. a shim folder instead of renaming files: the include names as the sources spell them on a
#    case-insensitive file system, and the MSVC-only functions
shim=$out/shim; mkdir -p "$shim"
ln -sf "$src/Commun/cabac.h" "$shim/CABAC.h"
ln -sf "$src/BaseFAMC/fileio.h" "$shim/FileIO.h"
ln -sf "$src/BaseFAMC/hierarchicalPartitionner.h" "$shim/HierarchicalPartitionner.h"
ln -sf "$src/ld3dmc/MeshTypes.h" "$shim/meshtypes.h"
ln -sf "$src/ld3dmc/FAMCCabacVx3Decoder.h" "$shim/FamcCabacVx3Decoder.h"
printf '#include <string.h>\n' > "$shim/String.h"
cat > "$shim/compat.h" <<'EOC'
/* MSVC-only functions and the standard headers the reference relies on MSVC to include */
#ifndef OPENFAMC_COMPAT_H
#define OPENFAMC_COMPAT_H
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
static inline char* _strtime(char* b) { time_t t = time(0); strftime(b, 9, "%H:%M:%S", localtime(&t)); return b; }
static inline char* _strdate(char* b) { time_t t = time(0); strftime(b, 9, "%m/%d/%y", localtime(&t)); return b; }
#endif
EOC
# 3. compile (ld3dmc needs C++11 for its scoped enum names; -fpermissive for the rest of MSVC's
#    leniency) and link the two programs; the Win32-only ctm-tools and openctm targets are not built
inc="-I$shim -I$src/Commun -I$src/BaseFAMC -I$src/ld3dmc -I$src -include $shim/compat.h"
mkdir -p "$out/obj"
compile() {  # STD SOURCES...
  local std=$1; shift
  for f in "$@"; do
    g++ -std=$std -O2 -w -fpermissive $inc -c "$src/$f" -o "$out/obj/$(echo "$f" | tr / _).o"
  done
}
cd "$src"
compile gnu++98 BaseFAMC/*.cpp Commun/*.cpp FAMCDecoder/*.cpp FAMCEncoder/*.cpp
compile gnu++11 ld3dmc/*.cpp ld3dmc/*.cc
cd "$out"
g++ -o FAMCDecoder obj/FAMCDecoder_*.o obj/Commun_*.o obj/BaseFAMC_*.o obj/ld3dmc_*.o
g++ -o FAMCEncoder obj/FAMCEncoder_*.o obj/Commun_*.o obj/BaseFAMC_*.o obj/ld3dmc_*.o
echo "built $out/FAMCEncoder and $out/FAMCDecoder"
