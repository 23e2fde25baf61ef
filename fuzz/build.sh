#!/usr/bin/env bash
# Builds the scene parser fuzzer (libFuzzer + ASan + UBSan, clang) from only the sources it
# needs, not the whole library, and runs it on fuzz/corpus for a bounded time.
#
#   fuzz/build.sh OUTDIR [SECONDS]     (default 60 s; exit status non-zero on a crash)
#
# OUTDIR gets the binary, the working corpus (new inputs; fuzz/corpus is only read) and any
# crash-* / timeout-* / leak-* reproducer. Rerun one with: OUTDIR/scene_parser_fuzz FILE
set -euo pipefail

out=${1:?usage: fuzz/build.sh OUTDIR [SECONDS]}
seconds=${2:-60}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cxx=${CXX_FUZZ:-clang++-14}
eigen_flags=$(pkg-config --cflags eigen3 2>/dev/null || echo "-I/usr/include/eigen3")

sources=(
  "$root/fuzz/scene_parser_fuzz.cpp"
  "$root/src/math/pose.cpp"
  "$root/src/scene/scene_error.cpp"
  "$root/src/scene/scene_grip_reader.cpp"
  "$root/src/scene/scene_names.cpp"
  "$root/src/scene/scene_object_readers.cpp"
  "$root/src/scene/scene_parser.cpp"
  "$root/src/scene/scene_pose_reader.cpp"
  "$root/src/scene/scene_robot_readers.cpp"
  "$root/src/scene/task_reader.cpp"
  "$root/src/scene/yaml_document.cpp"
  "$root/src/scene/yaml_reader.cpp"
  # A workpiece's reserved frame names come from the workpiece itself (scene_names.cpp), and a
  # declared grip frame is checked against its shape (grip_frame_check.cpp).
  "$root/src/world/geometry.cpp"
  "$root/src/world/grip_frame_check.cpp"
  "$root/src/world/grip_sites.cpp"
  "$root/src/world/mesh_grips.cpp"
  "$root/src/world/mass_properties.cpp"
  "$root/src/world/workpiece.cpp"
  # geometry.cpp's volume of a mesh shape reads the mesh file (assimp).
  "$root/src/world/mesh_cache.cpp"
  "$root/src/world/mesh_mass.cpp"
  "$root/src/world/triangle_mesh.cpp"
)

mkdir -p "$out/corpus"
# shellcheck disable=SC2086  # eigen_flags is a list of flags
"$cxx" -std=c++20 -O1 -g -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I"$root/include" -I"$root/src" $eigen_flags \
  "${sources[@]}" -lyaml-cpp -lassimp -o "$out/scene_parser_fuzz"

# -timeout: one input may take at most 10 s (the parser bounds its work; a hang is a bug).
"$out/scene_parser_fuzz" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
  -dict="$root/fuzz/scene.dict" -artifact_prefix="$out/" -print_final_stats=1 \
  "$out/corpus" "$root/fuzz/corpus"
