#!/usr/bin/env bash
# slughorn set-up / build / run / test entry point.
#
#   ./build.sh demo          install deps, build, render the headless osgSlug demo to out/demo.png
#   ./build.sh gallery       build, run every demo headless, compose out/gallery.png (a contact sheet)
#   ./build.sh test          install deps, build, run all tests (except stress/bench labels)
#   ./build.sh build         install deps, configure and build into build/
#   ./build.sh stress        build, run the tests labelled "stress"
#   ./build.sh bench [name]  build with benchmarks, run build/bin/slughorn_bench_<name> (or all)
#   ./build.sh sanitize      ASan+UBSan Debug build in build-asan/, run the tests there
#   ./build.sh fuzz [secs]   clang libFuzzer build in build-fuzz/, run each fuzzer (default 60 s)
#   ./build.sh fuzz budget [harness...]  the same, to issue 19's budgets (1,000,000 runs per atlas
#                            reader on $JOBS cores, 10 min per other harness; 1 s, 256 MB per input), then a table
#   ./build.sh ci-sanitize [secs]  clang ASan+UBSan in build-fuzz/: the library's unit tests, then
#                            each fuzzer for a few seconds (default 10 s) from a fixed seed; what
#                            CI runs beside `test`
#   ./build.sh tsan          clang ThreadSanitizer build in build-tsan/, run the GL tests there
#                            (test_threading.cpp: every osgViewer threading model, two contexts)
#   ./build.sh deps          only install missing Debian packages
#   ./build.sh clean         remove build/, build-asan/, build-fuzz/, build-tsan/, out/
#
# Environment: JOBS (default 2) parallel build/test jobs.
# To add a mode: write a mode_<name> function below (a "-" in the name is "_" there) and list it
# in usage().
set -euo pipefail

# Debian packages the whole project needs (libraries, tests, GL, tools). Extend here.
PACKAGES=(
  build-essential cmake pkg-config
  libfreetype-dev libcairo2-dev libglm-dev
  libgtest-dev libbenchmark-dev nlohmann-json3-dev
  fonts-dejavu-core libharfbuzz-dev libfribidi-dev libunibreak-dev python3-fonttools
  libopenscenegraph-dev openscenegraph
  libegl-dev libegl1-mesa-dev libgl1-mesa-dri
  xvfb xauth xdotool clang
  libpugixml-dev librsvg2-bin adwaita-icon-theme
)

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
cd "$ROOT"

BUILD_DIR=build
ASAN_DIR=build-asan
FUZZ_DIR=build-fuzz
TSAN_DIR=build-tsan
OUT_DIR=out
JOBS="${JOBS:-2}"
# Labels run by their own modes, not by `test`.
EXCLUDED_LABELS="stress|bench"

log() { printf '==> %s\n' "$*" >&2; }
die() { printf 'build.sh: error: %s\n' "$*" >&2; exit 1; }

usage() {
  sed -n '2,21p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

# Run as root directly, otherwise through sudo.
as_root() {
  if [[ "$(id -u)" -eq 0 ]]; then
    "$@"
  elif command -v sudo >/dev/null 2>&1; then
    sudo "$@"
  else
    die "need root (or sudo) to run: $*"
  fi
}

# Install only the packages from PACKAGES that are not installed yet.
deps() {
  local missing=() pkg status
  for pkg in "${PACKAGES[@]}"; do
    status="$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)"
    if [[ "$status" != "install ok installed" ]]; then
      missing+=("$pkg")
    fi
  done
  if [[ ${#missing[@]} -eq 0 ]]; then
    return 0
  fi
  log "installing missing packages: ${missing[*]}"
  # apt/dpkg stay quiet unless they fail; -o DPkg::Lock::Timeout waits for a
  # concurrent apt/dpkg run instead of failing on its lock.
  local aptlog
  aptlog="$(mktemp)"
  if ! as_root apt-get -o DPkg::Lock::Timeout=900 update -qq >"$aptlog" 2>&1 ||
     ! as_root env DEBIAN_FRONTEND=noninteractive \
         apt-get -o DPkg::Lock::Timeout=900 install -y -qq --no-install-recommends \
         "${missing[@]}" >>"$aptlog" 2>&1; then
    cat "$aptlog" >&2
    rm -f "$aptlog"
    die "installing packages failed: ${missing[*]}"
  fi
  rm -f "$aptlog"
}

# configure <dir> [cmake args...]: the build type defaults to RelWithDebInfo on first configure.
configure() {
  local dir="$1"; shift
  local args=()
  if [[ ! -f "$dir/CMakeCache.txt" ]]; then
    args+=(-DCMAKE_BUILD_TYPE=RelWithDebInfo)
  fi
  log "configuring $dir"
  cmake -S . -B "$dir" "${args[@]}" "$@"
}

# compile <dir>
compile() {
  log "building $1"
  cmake --build "$1" -j"$JOBS"
}

# run_ctest <dir> [ctest args...]
run_ctest() {
  local dir="$1"; shift
  ctest --test-dir "$dir" --output-on-failure "$@"
}

# LeakSanitizer's suppressions (system libraries' process-lifetime caches; each entry justified
# in the file) for every sanitized run: tests and fuzzers.
export LSAN_OPTIONS="suppressions=$ROOT/tests/sanitizers/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

# ---------------------------------------------------------------------------
# Modes
# ---------------------------------------------------------------------------
mode_deps() { :; }   # deps already ran

mode_build() {
  configure "$BUILD_DIR"
  compile "$BUILD_DIR"
}

mode_demo() {
  mode_build
  # The headless osgSlug scene (EGL pbuffer, no X server needed).
  local demo="$BUILD_DIR/bin/osgslug-demo"
  [[ -x "$demo" ]] || die "$demo was not built (osgSlug, FreeType and Cairo are needed)"
  mkdir -p "$OUT_DIR"
  "$demo" "$OUT_DIR/demo.png"
  log "wrote $ROOT/$OUT_DIR/demo.png"
  echo "$ROOT/$OUT_DIR/demo.png"
}

# The gallery: every program of examples/ with its arguments, OUT standing for its PNG
# (out/gallery/<program>.png). readme_tests checks that the list names every program.
GALLERY_DEMOS=(
  "slughorn-gl OUT"
  "osgslug-simple OUT --size 256"
  "osgslug-canvas OUT --size 256"
  "osgslug-emoji OUT --size 256"
  "osgslug-text OUT --size 256"
  "osgslug-ssbo OUT --size 256"
  "osgslug-clock OUT --size 256"
  "osgslug-subdivided OUT --size 256"
  "osgslug-perspective OUT --size 256"
  "osgslug-debug OUT --size 256"
  "osgslug-demo OUT --size 256"
  "osgslug-render data/slughorn1/dejavu-ascii.slugb & --out OUT --size 256"
  "osgslug-text-port OUT --size 256"
)

mode_gallery() {
  mode_build
  local dir="$OUT_DIR/gallery" entry word exe name args images=()
  mkdir -p "$dir"
  for entry in "${GALLERY_DEMOS[@]}"; do
    read -r -a args <<<"$entry"
    name="${args[0]}"
    exe="$BUILD_DIR/bin/$name"
    [[ -x "$exe" ]] || die "$exe was not built (osgSlug, FreeType and Cairo are needed)"
    local run=()
    for word in "${args[@]:1}"; do
      [[ "$word" == OUT ]] && word="$dir/$name.png"
      run+=("$word")
    done
    log "running $name"
    "$exe" "${run[@]}" >/dev/null
    images+=("$dir/$name.png")
  done
  "$BUILD_DIR/bin/slughorn-gallery" "$OUT_DIR/gallery.png" "${images[@]}" --cell 192 --columns 5
  log "wrote $ROOT/$OUT_DIR/gallery.png"
  echo "$ROOT/$OUT_DIR/gallery.png"
}

mode_test() {
  # Benchmarks too: the suite runs a smoke of each.
  configure "$BUILD_DIR" -DSLUGHORN_BUILD_BENCHMARKS=ON
  compile "$BUILD_DIR"
  run_ctest "$BUILD_DIR" -j"$JOBS" -LE "$EXCLUDED_LABELS"
}

mode_stress() {
  mode_build
  run_ctest "$BUILD_DIR" -L stress
}

mode_bench() {
  local name="${1:-}"
  configure "$BUILD_DIR" -DSLUGHORN_BUILD_BENCHMARKS=ON
  compile "$BUILD_DIR"
  local benches=()
  if [[ -n "$name" ]]; then
    local exe="$BUILD_DIR/bin/slughorn_bench_$name"
    if [[ ! -x "$exe" ]]; then
      local known=("$BUILD_DIR"/bin/slughorn_bench_*)
      if [[ -e "${known[0]}" ]]; then
        die "unknown benchmark '$name'; available: $(printf '%s ' "${known[@]##*/slughorn_bench_}")"
      fi
      die "unknown benchmark '$name'; no benchmarks were built (tests/bench is empty?)"
    fi
    benches=("$exe")
  else
    local exe
    for exe in "$BUILD_DIR"/bin/slughorn_bench_*; do
      [[ -x "$exe" ]] && benches+=("$exe")
    done
    [[ ${#benches[@]} -gt 0 ]] || die "no benchmarks were built (tests/bench is empty?)"
  fi
  local exe
  for exe in "${benches[@]}"; do
    log "running $exe"
    "$exe"
  done
}

mode_sanitize() {
  configure "$ASAN_DIR" -DSLUGHORN_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug
  compile "$ASAN_DIR"
  run_ctest "$ASAN_DIR" -j"$JOBS" -LE "$EXCLUDED_LABELS"
}

# libFuzzer harnesses and the seed directories of each (tests/fuzz/). FUZZERS_OSGSLUG need osgSlug
# and the osgdb_slug plugin in the sanitized build.
FUZZERS=(slughorn_fuzz_read slughorn_fuzz_text_layout slughorn_fuzz_font slughorn_fuzz_canvas slughorn_fuzz_svg)
FUZZERS_OSGSLUG=(slughorn_fuzz_plugin)
declare -A FUZZ_SEEDS=([slughorn_fuzz_read]="tests/fuzz/corpus data/slughorn1" [slughorn_fuzz_text_layout]="tests/fuzz/corpus_text"
  [slughorn_fuzz_font]="tests/fuzz/corpus_font" [slughorn_fuzz_canvas]="tests/fuzz/corpus_canvas" [slughorn_fuzz_svg]="tests/fuzz/corpus_svg"
  [slughorn_fuzz_plugin]="tests/fuzz/corpus data/slughorn1")

# configure_fuzz ON|OFF: the clang build in build-fuzz/, everything instrumented for libFuzzer,
# ASan and UBSan (a UBSan finding aborts), with osgSlug and the osgdb_slug plugin or without.
# `fuzz` builds the harnesses from it, `ci-sanitize` also the unit tests.
configure_fuzz() {
  local flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  CC=clang-14 CXX=clang++-14 configure "$FUZZ_DIR" -DSLUGHORN_BUILD_FUZZERS=ON -DSLUGHORN_BUILD_TESTS=ON \
    -DSLUGHORN_BUILD_TOOLS=ON "-DSLUGHORN_BUILD_OSGSLUG=$1" "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_C_FLAGS=$flags"
}

# run_fuzzers <seconds>|runs=<N> <harness...> [-- libFuzzer flag...]: each harness for <seconds>, or
# for N inputs in all as $JOBS libFuzzer jobs of N / $JOBS sharing its corpus (-jobs, one process per
# core; the jobs' logs, fuzz-K.log in logs/<harness>-jobs/, are joined into logs/<harness>.log). New
# inputs go to a scratch corpus per harness, the committed seeds stay as they are. Every harness runs
# even when one fails; a failing input is kept in $FUZZ_DIR/artifacts/ and printed in base64, so that
# a finding on a machine that is gone (CI) can be reproduced: base64 -d > input; <harness> input.
run_fuzzers() {
  local length="$1" fuzzer seeds status=0 found dir fuzzers=()
  shift
  while [[ $# -gt 0 && "$1" != "--" ]]; do
    fuzzers+=("$1")
    shift
  done
  [[ $# -gt 0 ]] && shift
  mkdir -p "$FUZZ_DIR/artifacts" "$FUZZ_DIR/logs"
  for fuzzer in "${fuzzers[@]}"; do
    mkdir -p "$FUZZ_DIR/corpus/$fuzzer"
    read -r -a seeds <<<"${FUZZ_SEEDS[$fuzzer]}"
    found=0
    rm -f -- "$FUZZ_DIR/artifacts/$fuzzer-"*
    if [[ "$length" == runs=* ]]; then
      dir="$FUZZ_DIR/logs/$fuzzer-jobs"
      log "fuzzing $fuzzer for ${length#runs=} inputs ($JOBS jobs)"
      rm -rf -- "$dir"
      mkdir -p "$dir"
      (cd "$dir" && "$ROOT/$FUZZ_DIR/bin/$fuzzer" -jobs="$JOBS" -workers="$JOBS" -runs=$((${length#runs=} / JOBS)) -print_final_stats=1 "$@" \
        -artifact_prefix="$ROOT/$FUZZ_DIR/artifacts/$fuzzer-" "$ROOT/$FUZZ_DIR/corpus/$fuzzer" "${seeds[@]/#/$ROOT/}") || found=$?
      cat "$dir"/fuzz-*.log > "$FUZZ_DIR/logs/$fuzzer.log"
    else
      log "fuzzing $fuzzer for $length s"
      # libFuzzer's output is kept per harness too: fuzz_summary reads its final stats.
      "$FUZZ_DIR/bin/$fuzzer" -max_total_time="$length" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
        "$@" -artifact_prefix="$FUZZ_DIR/artifacts/$fuzzer-" "$FUZZ_DIR/corpus/$fuzzer" "${seeds[@]}" \
        2> >(tee "$FUZZ_DIR/logs/$fuzzer.log" >&2) || found=$?
    fi
    if ((found != 0)); then
      status=$found
      log "$fuzzer failed with status $found"
      print_artifacts "$fuzzer"
    fi
  done
  return "$status"
}

# print_artifacts <harness>: each input it kept in $FUZZ_DIR/artifacts/, in base64.
print_artifacts() {
  local artifact
  for artifact in "$FUZZ_DIR/artifacts/$1-"*; do
    [[ -f "$artifact" ]] || continue
    log "input $artifact ($(stat -c %s "$artifact") bytes), base64 (first 6000 characters):"
    base64 -w 120 "$artifact" | head -c 6000 >&2
    echo >&2
  done
}

# Issue 19's fuzz budgets: the atlas file reader (serial::read: .slug and .slugb, the project's
# format and 1.x's) runs 1,000,000 inputs, every other harness 10 minutes, the osgdb_slug plugin's
# readNode included (it reads through serial::read, then builds a scene; each of its inputs is read
# twice: about 80 a second on a free core of a 2-core box under ASan, so its million would take about
# 2 hours of both cores, and far more beside other work). A finding ends that harness's run. An input over 1 s
# (-timeout) or one allocation over 256 MB (-malloc_limit_mb) is a finding; -report_slow_units=1
# keeps an input of a second or more as a slow-unit artifact. libFuzzer's times are wall-clock: on
# a loaded machine (a run under nice, beside builds) a starved process's 20 ms input can take
# seconds, so FUZZ_TIMEOUT (default 1) raises -timeout there; the slow-unit artifacts and the
# corpus's slowest then say which inputs took a second or more. The 256 MB of memory per input is
# checked when the corpus is replayed (FUZZ_REPLAY_LIMITS): the fuzzing process itself also holds
# its growing corpus in memory (the atlas readers' seeds are up to 290 KB: after some 50,000 runs
# that corpus alone is 130 MB), so it runs under libFuzzer's default process limit of 2 GB.
FUZZ_ATLAS_READERS=(slughorn_fuzz_read)
FUZZ_LIMITS=(-malloc_limit_mb=256 "-timeout=${FUZZ_TIMEOUT:-1}" -report_slow_units=1)
FUZZ_REPLAY_LIMITS=("${FUZZ_LIMITS[@]}" -rss_limit_mb=256 -print_final_stats=1)
# ASan holds freed memory in a quarantine of 256 MB by default, which alone fills the process
# limit above (the plugin's harness peaked at 480 MB with it, 152 MB with 16 MB); 16 MB still
# catches a use of memory freed by the same or a recent input.
FUZZ_BUDGET_ASAN_OPTIONS="quarantine_size_mb=16${ASAN_OPTIONS:+:$ASAN_OPTIONS}"

# fuzz_replay <harness>: its corpus (seeds and what fuzzing kept) run once each under the
# per-input limits, 256 MB of process memory included; prints the slowest input in ms (libFuzzer's
# own figure, stat::slowest_unit_time_sec, is whole seconds) and the replay's peak RSS in MB, or
# fails when an input broke a limit.
fuzz_replay() {
  local fuzzer="$1" seeds
  read -r -a seeds <<<"${FUZZ_SEEDS[$fuzzer]}"
  find "$FUZZ_DIR/corpus/$fuzzer" "${seeds[@]}" -type f -print0 |
    xargs -0 -r "$FUZZ_DIR/bin/$fuzzer" "${FUZZ_REPLAY_LIMITS[@]}" -artifact_prefix="$FUZZ_DIR/artifacts/$fuzzer-replay-" 2>&1 |
    awk '/^Executed .* in [0-9]+ ms$/ { ms = $(NF - 1) + 0; if (ms > max) max = ms }
      $1 == "stat::peak_rss_mb:" { if ($2 + 0 > peak) peak = $2 + 0 }
      /^SUMMARY: / { failed = 1 }
      END { printf "%s %s\n", (failed ? "FAILED" : max + 0), peak + 0 }'
}

# fuzz_stat <log> <name>: libFuzzer's stat::<name> in <log> (-print_final_stats=1), or "-": the
# sum over the log's processes for the executions (a jobs run's log holds one per job), else
# the largest.
fuzz_stat() {
  awk -v key="stat::$2:" -v sum="$([[ $2 == number_of_executed_units ]] && echo 1)" \
    '$1 == key { if (!seen || sum) value += $2; else if ($2 + 0 > value) value = $2 + 0; seen = 1 }
     END { print (seen ? value : "-") }' "$1"
}

# fuzz_summary <harness...>: one row per harness from its log and artifacts: executions, crashes
# (crash, timeout and out-of-memory artifacts), leaks, slow inputs (a second or more), libFuzzer's
# slowest input (whole seconds), the fuzzing process's peak RSS (its corpus included), then its
# corpus replayed (fuzz_replay): the slowest input (ms) and the replay's peak RSS, the per-input
# memory figure ("FAILED" where an input broke a limit there; its artifact is `<harness>-replay-*`).
fuzz_summary() {
  local fuzzer logfile crashes leaks slow replay
  printf '%-26s %11s %8s %6s %5s %9s %12s %10s %14s\n' harness executions crashes leaks slow slowest_s fuzz_peak_MB corpus_ms input_peak_MB
  for fuzzer in "$@"; do
    logfile="$FUZZ_DIR/logs/$fuzzer.log"
    crashes=$(find "$FUZZ_DIR/artifacts" -name "$fuzzer-crash-*" -o -name "$fuzzer-timeout-*" -o -name "$fuzzer-oom-*" | wc -l)
    leaks=$(find "$FUZZ_DIR/artifacts" -name "$fuzzer-leak-*" | wc -l)
    slow=$(find "$FUZZ_DIR/artifacts" -name "$fuzzer-slow-unit-*" | wc -l)
    read -r -a replay <<<"$(fuzz_replay "$fuzzer")"
    printf '%-26s %11s %8s %6s %5s %9s %12s %10s %14s\n' "$fuzzer" "$(fuzz_stat "$logfile" number_of_executed_units)" "$crashes" \
      "$leaks" "$slow" "$(fuzz_stat "$logfile" slowest_unit_time_sec)" "$(fuzz_stat "$logfile" peak_rss_mb)" "${replay[0]}" "${replay[1]}"
  done
}

# fuzz [seconds] | fuzz budget [harness...]: the budgets of every harness, or of those named.
mode_fuzz() {
  local seconds="${1:-60}" status=0 fuzzer others=() readers=() chosen=("${@:2}")
  configure_fuzz ON
  cmake --build "$FUZZ_DIR" -j"$JOBS" --target "${FUZZERS[@]}" "${FUZZERS_OSGSLUG[@]}"
  if [[ "$seconds" != budget ]]; then
    run_fuzzers "$seconds" "${FUZZERS[@]}" "${FUZZERS_OSGSLUG[@]}"
    return
  fi
  ((${#chosen[@]})) || chosen=("${FUZZERS[@]}" "${FUZZERS_OSGSLUG[@]}")
  for fuzzer in "${chosen[@]}"; do
    [[ " ${FUZZERS[*]} ${FUZZERS_OSGSLUG[*]} " == *" $fuzzer "* ]] || die "no fuzz harness '$fuzzer'"
    if [[ " ${FUZZ_ATLAS_READERS[*]} " == *" $fuzzer "* ]]; then readers+=("$fuzzer"); else others+=("$fuzzer"); fi
  done
  export ASAN_OPTIONS="$FUZZ_BUDGET_ASAN_OPTIONS"
  # The timed runs first: their end is known. The atlas reader's run ends by count: about 3 hours
  # on one core of a 2-core box (100 inputs/s under ASan: its seeds are up to 290 KB), split over
  # $JOBS cores.
  ((${#others[@]} == 0)) || run_fuzzers 600 "${others[@]}" -- "${FUZZ_LIMITS[@]}" || status=$?
  ((${#readers[@]} == 0)) || run_fuzzers runs=1000000 "${readers[@]}" -- "${FUZZ_LIMITS[@]}" || status=$?
  log "fuzz budget summary"
  fuzz_summary "${others[@]}" "${readers[@]}"
  return "$status"
}

# The library's own tests (label unit; osgSlug's GL tests stay in `sanitize`) under clang's ASan
# and UBSan, then a short run of every fuzzer: CI's sanitized step. The tests are built without
# osgSlug (with it, "all" would be osgSlug's tests and examples too); then osgSlug and the plugin
# are added for FUZZERS_OSGSLUG alone (about 100 s of compiling, one minute on 2 cores). CI is a
# gate, not a search: its fuzzers start from a fixed seed, so what a CI run tries, a local run of
# as many seconds tries too (searching with fresh seeds is `fuzz`'s job).
mode_ci_sanitize() {
  local seconds="${1:-10}"
  configure_fuzz OFF
  compile "$FUZZ_DIR"
  run_ctest "$FUZZ_DIR" -j"$JOBS" -L unit
  configure_fuzz ON
  cmake --build "$FUZZ_DIR" -j"$JOBS" --target "${FUZZERS_OSGSLUG[@]}"
  run_fuzzers "$seconds" "${FUZZERS[@]}" "${FUZZERS_OSGSLUG[@]}" -- -seed=1
}

# osgSlug's GL tests (ctest label gl) under clang's ThreadSanitizer: test_threading.cpp runs two
# contexts under every osgViewer threading model while the update traversal changes text and
# layers. Any report fails a test (TSan's exit code); Mesa, OSG and system libraries are not
# instrumented, so the suppressions (each justified in the file) cover their frames only.
mode_tsan() {
  local flags="-fsanitize=thread -fno-omit-frame-pointer"
  CC=clang-14 CXX=clang++-14 configure "$TSAN_DIR" -DSLUGHORN_BUILD_TOOLS=OFF \
    "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_C_FLAGS=$flags"
  cmake --build "$TSAN_DIR" -j"$JOBS" --target osgSlug_tests
  TSAN_OPTIONS="suppressions=$ROOT/tests/sanitizers/tsan.supp second_deadlock_stack=1${TSAN_OPTIONS:+ $TSAN_OPTIONS}" \
    run_ctest "$TSAN_DIR" -j"$JOBS" -L gl
}

mode_clean() {
  log "removing $BUILD_DIR $ASAN_DIR $FUZZ_DIR $TSAN_DIR $OUT_DIR"
  rm -rf -- "$BUILD_DIR" "$ASAN_DIR" "$FUZZ_DIR" "$TSAN_DIR" "$OUT_DIR"
}

main() {
  local mode="${1:-}"
  case "$mode" in
    -h|--help|help) usage; exit 0 ;;
    "") usage >&2; exit 2 ;;
  esac
  shift
  local fn="mode_${mode//-/_}"
  if ! declare -F "$fn" >/dev/null; then
    usage >&2
    die "unknown mode '$mode'"
  fi
  deps
  "$fn" "$@"
}

main "$@"
