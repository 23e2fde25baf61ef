#!/usr/bin/env bash
# Builds the fuzzers (libFuzzer + ASan + UBSan, clang) and runs each on its seed corpus for a
# bounded time: the scene parser on fuzz/corpus, centric's URDF importer on fuzz/urdf_corpus,
# building a cell from an in-memory scene on the shipped scenes and fuzz/corpus. The first two
# are built from only the sources they need; the cell builder instruments the scene sources
# (src/scene) and links the rest of the library from a Release build (RELEASE_BUILD, default
# build/: its src/libcentric.a), which would take most of CI's time to build again under clang.
#
#   fuzz/build.sh OUTDIR [SECONDS] [RELEASE_BUILD]   (default 60 s each; non-zero on a crash)
#
# OUTDIR gets the binaries, each one's working corpus (OUTDIR/<name>_corpus: new inputs, kept
# between runs; the seed corpora are only read) and any crash-* / timeout-* / leak-*
# reproducer. Rerun one with: OUTDIR/scene_parser_fuzz FILE (or OUTDIR/urdf_import_fuzz FILE)
set -euo pipefail

out=${1:?usage: fuzz/build.sh OUTDIR [SECONDS]}
seconds=${2:-60}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
release=${3:-$root/build}
cxx=${CXX_FUZZ:-clang++-14}
# The cell builder's scene sources are the most to compile: through ccache where there is one.
launcher=$(command -v ccache || true)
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
  "$root/src/world/bounded_io_system.cpp"
)

# fuzz NAME DICT_OR_EMPTY SEEDS LIBS LEAKS ARGS...: build and run one fuzzer. SEEDS: seed folders
# (space-separated); LEAKS "no" turns leak detection off (during the run and at its exit); ARGS:
# the .cpp sources and any further compiler flags. Each source is compiled on its own (ccache
# then keeps it), nproc at a time.
fuzz() {
  local name=$1 dict=$2 seeds=$3 libs=$4 leaks=$5
  shift 5
  local flags=() sources=() objects=() arg
  for arg in "$@"; do
    if [[ $arg == *.cpp ]]; then sources+=("$arg"); else flags+=("$arg"); fi
  done
  local objdir="$out/obj/$name"
  mkdir -p "$objdir" "$out/${name}_corpus"
  # shellcheck disable=SC2086  # eigen_flags is a list of flags
  local compile=($launcher "$cxx" -std=c++20 -O1 -g -fno-omit-frame-pointer
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -I"$root/include" -I"$root/src" $eigen_flags
    -DCENTRIC_SOURCE_MODELS_DIR="\"$root/models\"" -DCENTRIC_INSTALLED_MODELS_DIR="\"/nonexistent\""
    "${flags[@]}")
  printf '%q ' "${compile[@]}" > "$objdir/compile.sh"
  echo '-c "$1" -o "$2"' >> "$objdir/compile.sh"
  local i
  for arg in "${sources[@]}"; do
    local rel=${arg#"$root"/}
    objects+=("$objdir/${rel//\//_}.o")
  done
  for i in "${!sources[@]}"; do printf '%s\0%s\0' "${sources[i]}" "${objects[i]}"; done |
    xargs -0 -n2 -P"$(nproc)" bash "$objdir/compile.sh"
  # shellcheck disable=SC2086  # libs is a list of flags
  "$cxx" -fsanitize=fuzzer,address,undefined "${objects[@]}" $libs -o "$out/$name"
  local asan_options=${ASAN_OPTIONS:-} run_flags=""
  if [ "$leaks" = no ]; then
    asan_options="detect_leaks=0${asan_options:+:$asan_options}"
    run_flags="-detect_leaks=0"
  fi
  # -timeout: one input may take at most 10 s (the readers bound their work; a hang is a bug).
  # shellcheck disable=SC2086  # run_flags and seeds are lists
  ASAN_OPTIONS=$asan_options "$out/$name" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    ${dict:+-dict="$dict"} $run_flags -artifact_prefix="$out/" -print_final_stats=1 \
    "$out/${name}_corpus" $seeds
}

echo "== scene_parser_fuzz"
fuzz scene_parser_fuzz "$root/fuzz/scene.dict" "$root/fuzz/corpus" "-lyaml-cpp -lassimp" yes "${sources[@]}"

# The URDF importer, up to its model. (urdfdom keeps a loop of links allocated for ever: the
# importer refuses a joint tree with a loop before urdfdom reads it, so leaks are reported.)
echo "== urdf_import_fuzz"
fuzz urdf_import_fuzz "" "$root/fuzz/urdf_corpus" "-lurdfdom_model -lconsole_bridge -ltinyxml2 -lassimp -lyaml-cpp -lqhull_r" \
  yes \
  "$root/fuzz/urdf_import_fuzz.cpp" \
  "$root/src/robot/urdf_import.cpp" \
  "$root/src/robot/urdf_joint_tree.cpp" \
  "$root/src/robot/urdf_shape_line.cpp" \
  "$root/src/robot/urdf_values.cpp" \
  "$root/src/robot/urdf_xml_check.cpp" \
  "$root/src/robot/robot_model.cpp" \
  "$root/src/robot/limit_defaults.cpp" \
  "$root/src/robot/resource_path.cpp" \
  "$root/src/robot/model_file.cpp" \
  "$root/src/planning/convex_hull.cpp" \
  "$root/src/math/pose.cpp" \
  "$root/src/world/geometry.cpp" \
  "$root/src/world/mass_properties.cpp" \
  "$root/src/world/mesh_cache.cpp" \
  "$root/src/world/mesh_mass.cpp" \
  "$root/src/world/triangle_mesh.cpp" \
  "$root/src/world/bounded_io_system.cpp"

# Building a cell: the scene sources instrumented, the rest of the library as the Release build
# compiled it (its scene objects taken out of a copy of the archive, so that only the
# instrumented ones are linked). Compiled with NDEBUG as the Release objects are.
echo "== cell_build_fuzz"
archive="$release/src/libcentric.a"
[ -f "$archive" ] || { echo "fuzz/build.sh: $archive not found: build the Release library first" >&2; exit 1; }
scene_sources=()
for f in "$root"/src/scene/*.cpp; do
  [ "$(basename "$f")" = physics_factory.cpp ] || scene_sources+=("$f")  # centric_physics's
done
mkdir -p "$out/lib"
cp "$archive" "$out/lib/libcentric_without_scene.a"
members=()
for f in "${scene_sources[@]}"; do members+=("$(basename "$f").o"); done
ar d "$out/lib/libcentric_without_scene.a" "${members[@]}"
fuzz cell_build_fuzz "$root/fuzz/scene.dict" "$root/scenes $root/fuzz/corpus" \
  "$out/lib/libcentric_without_scene.a -lyaml-cpp -lurdfdom_model -lconsole_bridge -ltinyxml2 -lfcl -lompl -lassimp -lqhull_r -lpthread" \
  yes \
  -DNDEBUG -DCENTRIC_FUZZ_SCENE_FILE="\"$root/scenes/fuzz.yaml\"" \
  "$root/fuzz/cell_build_fuzz.cpp" "${scene_sources[@]}"
