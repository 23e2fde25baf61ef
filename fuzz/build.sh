#!/usr/bin/env bash
# Builds the fuzzers (libFuzzer + ASan + UBSan, clang) from only the sources each needs, not the
# whole library, and runs each on its seed corpus for a bounded time: the scene parser on
# fuzz/corpus, centric's URDF importer on fuzz/urdf_corpus.
#
#   fuzz/build.sh OUTDIR [SECONDS]     (default 60 s each; exit status non-zero on a crash)
#
# OUTDIR gets the binaries, each one's working corpus (OUTDIR/<name>_corpus: new inputs, kept
# between runs; the seed corpora are only read) and any crash-* / timeout-* / leak-*
# reproducer. Rerun one with: OUTDIR/scene_parser_fuzz FILE (or OUTDIR/urdf_import_fuzz FILE)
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

# fuzz NAME DICT_OR_EMPTY SEEDS LIBS LEAKS SOURCES...: build and run one fuzzer; LEAKS "no"
# turns leak detection off (during the run and at its exit).
fuzz() {
  local name=$1 dict=$2 seeds=$3 libs=$4 leaks=$5
  shift 5
  local asan_options=${ASAN_OPTIONS:-} run_flags=""
  if [ "$leaks" = no ]; then
    asan_options="detect_leaks=0${asan_options:+:$asan_options}"
    run_flags="-detect_leaks=0"
  fi
  mkdir -p "$out/${name}_corpus"
  # shellcheck disable=SC2086  # eigen_flags, libs and run_flags are lists of flags
  "$cxx" -std=c++20 -O1 -g -fno-omit-frame-pointer \
    -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -I"$root/include" -I"$root/src" $eigen_flags \
    -DCENTRIC_SOURCE_MODELS_DIR="\"$root/models\"" -DCENTRIC_INSTALLED_MODELS_DIR="\"/nonexistent\"" \
    "$@" $libs -o "$out/$name"
  # -timeout: one input may take at most 10 s (the readers bound their work; a hang is a bug).
  # shellcheck disable=SC2086
  ASAN_OPTIONS=$asan_options "$out/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    ${dict:+-dict="$dict"} $run_flags -artifact_prefix="$out/" -print_final_stats=1 \
    "$out/${name}_corpus" "$seeds"
}

echo "== scene_parser_fuzz"
fuzz scene_parser_fuzz "$root/fuzz/scene.dict" "$root/fuzz/corpus" "-lyaml-cpp -lassimp" yes "${sources[@]}"

# The URDF importer, up to its model: urdfdom itself leaks what it parsed when a joint is its
# own parent (a shared_ptr cycle inside urdf::parseURDF), so leaks are not reported here.
echo "== urdf_import_fuzz"
fuzz urdf_import_fuzz "" "$root/fuzz/urdf_corpus" "-lurdfdom_model -lconsole_bridge -lassimp -lyaml-cpp" \
  no \
  "$root/fuzz/urdf_import_fuzz.cpp" \
  "$root/src/robot/urdf_import.cpp" \
  "$root/src/robot/robot_model.cpp" \
  "$root/src/robot/limit_defaults.cpp" \
  "$root/src/robot/resource_path.cpp" \
  "$root/src/robot/model_file.cpp" \
  "$root/src/math/pose.cpp" \
  "$root/src/world/geometry.cpp" \
  "$root/src/world/mass_properties.cpp" \
  "$root/src/world/mesh_cache.cpp" \
  "$root/src/world/mesh_mass.cpp" \
  "$root/src/world/triangle_mesh.cpp"
