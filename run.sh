#!/usr/bin/env bash
# officebot's one entry point for a fresh Debian 12 machine: installs what is missing (the
# packages of the job's lists, below), configures, builds, then runs a job.
#
#   ./run.sh main [ARGS...]   the main job: the paper's experiments (report in out/paper/)
#   ./run.sh test             builds the whole test suite and runs it with ctest
#   ./run.sh asan             the whole suite under the address/undefined/leak sanitizers
#   ./run.sh build PRESET     only configure and build (dev, release, asan, ci, main, package, fuzz)
#   ./run.sh package          builds the .deb (CPack, dependencies from dpkg-shlibdeps) into
#                             build/package/officebot_VERSION_ARCH.deb
#   ./run.sh fuzz [SECONDS]   builds the fuzz preset (clang, libFuzzer) and fuzzes every loader for
#                             SECONDS each (default 60); exits 1 when a target found a crash
#
# Package lists (docs/install.md): debian-packages.txt for building and the main job, and what the
# other jobs add: -test.txt (test, asan, build dev|release|ci|asan; with -package.txt),
# -package.txt (package), -fuzz.txt (fuzz, build fuzz).
set -euo pipefail
cd "$(dirname "$0")"

die() { echo "run.sh: $*" >&2; exit 2; }

# install_packages [LIST...]: debian-packages.txt and debian-packages-LIST.txt for each LIST.
install_packages() {
  local wanted=() missing=() files=(debian-packages.txt) l
  for l in "$@"; do files+=("debian-packages-$l.txt"); done
  mapfile -t wanted < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' "${files[@]}" | grep -v '^$')
  for p in "${wanted[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "run.sh: installing ${missing[*]}" >&2
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || die "missing packages (${missing[*]}): run as root or install sudo"
    sudo=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

build() {
  local preset=$1
  shift
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$(nproc)" "$@"
}

# The package lists a preset's build needs beyond debian-packages.txt: the presets that build the
# tests need GoogleTest and Benchmark (and the suite's package and MPI tests); `main` builds no tests.
preset_lists() {
  case "$1" in
    main) ;;
    package) echo package ;;
    fuzz) echo fuzz ;;
    *) echo test package ;;
  esac
}

# The fuzz targets (tests/fuzz/inputs.hpp), in the order they run.
fuzz_targets=(office mesh robot modules library tasks experiment)

# The seeds of a fuzz target: the shipped files it reads, the bad-input catalogue's cases of its
# loader and the cases fuzzing found before (tests/data/fuzz/TARGET/).
fuzz_seeds() {
  case "$1" in
    office) ls assets/office/*.yaml ;;
    mesh) ls assets/office/office.obj assets/office/office.gltf tests/fuzz/seeds/mesh/* ;;
    robot) ls assets/robots/*.yaml ;;
    modules) ls assets/networks/*.yaml tests/data/bad/module-unknown-proposition.yaml ;;
    library) ls assets/library/*.yaml tests/data/bad/library-cycle.yaml ;;
    tasks) find experiments -path '*/tasks/*' -name '*.yaml'; ls tests/data/bad/*tasks*.yaml ;;
    experiment) find experiments -name '*.yaml' ! -path '*/tasks/*'; ls tests/data/bad/*.yaml ;;
  esac
  if [ -d "tests/data/fuzz/$1" ]; then find "tests/data/fuzz/$1" -type f; fi
}

# Fuzzes every target for $1 seconds, one after the other (docs/reliability.md, "Fuzzing"). The
# corpus grows in build/fuzz/corpus/TARGET across runs; crashes, leaks and timeouts are written to
# build/fuzz/findings/TARGET/, never into the source tree.
fuzz() {
  local seconds=$1 root=$PWD status=0 rows=()
  export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1"
  for t in "${fuzz_targets[@]}"; do
    local work=build/fuzz/work/$t seeds=build/fuzz/seeds/$t corpus=build/fuzz/corpus/$t findings=build/fuzz/findings/$t
    rm -rf "$work" "$seeds"
    mkdir -p "$work" "$seeds" "$corpus" "$findings"
    local f
    while read -r f; do cp "$f" "$seeds/${f//\//_}"; done < <(fuzz_seeds "$t")
    local max_len=16384 dict=tests/fuzz/yaml.dict
    if [ "$t" = mesh ]; then max_len=131072 dict=tests/fuzz/mesh.dict; fi
    local before after
    before=$(find "$findings" -type f | wc -l)
    echo "run.sh: fuzzing $t for ${seconds} s" >&2
    local start=$SECONDS
    # -jobs=1: one job in a child process, its output in $work/fuzz-0.log.
    (cd "$work" && "$root/build/fuzz/tests/fuzz/fuzz_$t" -jobs=1 -max_total_time="$seconds" -timeout=10 \
      -max_len="$max_len" -dict="$root/$dict" -print_final_stats=1 -artifact_prefix="$root/$findings/" \
      "$root/$corpus" "$root/$seeds" >parent.log 2>&1) || true
    local log=$work/fuzz-0.log execs rate result=ok took=$((SECONDS - start))
    [ -f "$log" ] || log=$work/parent.log   # the job never started: libFuzzer's own complaint
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    after=$(find "$findings" -type f | wc -l)
    if [ "$after" -gt "$before" ] || grep -qE '^==[0-9]+==ERROR|deadly signal|runtime error:' "$log"; then
      result="FOUND: $(grep -m1 -E '^==[0-9]+==ERROR|deadly signal|runtime error:|ALARM|out-of-memory' "$log" | cut -c1-120)"
      grep -m1 'Test unit written to' "$log" >&2 || true
      status=1
    fi
    rows+=("$(printf '%-11s %6s s %12s executions %8s exec/s   %s' "$t" "$took" "${execs:-?}" "${rate:-?}" "$result")")
  done
  printf '%s\n' "${rows[@]}"
  return "$status"
}

job=${1:-}
[ -n "$job" ] || die "usage: ./run.sh main|test|asan|build PRESET|package|fuzz [SECONDS]"
shift
case "$job" in
  main)
    # Only debian-packages.txt: the main preset is the release build without the tests and
    # benchmarks (no GoogleTest, Benchmark or Chromium on the machine), in build/main.
    install_packages
    build main --target officebot
    # A fresh run goes to out/paper.next and replaces out/paper only once it is complete, so an
    # interrupted run never damages the last report (--resume continues out/paper itself).
    case " $* " in
      *" --resume "*) exec build/main/app/officebot run experiments/paper.yaml --out out/paper "$@" ;;
    esac
    rm -rf out/paper.next
    build/main/app/officebot run experiments/paper.yaml --out out/paper.next "$@"
    rm -rf out/paper.prev
    [ ! -e out/paper ] || mv out/paper out/paper.prev
    mv out/paper.next out/paper
    rm -rf out/paper.prev
    echo "run.sh: report in out/paper/report.html" >&2
    ;;
  test)
    install_packages test package
    build ci
    exec ctest --preset ci -j "$(nproc)" "$@"
    ;;
  asan)
    # The whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer on,
    # tests/sanitizers/lsan.supp), with the 100-episode leak check that only this preset has.
    install_packages test package
    build asan
    exec ctest --preset asan -j "$(nproc)" "$@"
    ;;
  build)
    preset=${1:-release}
    case "$preset" in
      dev|release|asan|ci|main|package|fuzz) ;;
      *) die "unknown preset '$preset' (expected dev, release, asan, ci, main, package or fuzz)" ;;
    esac
    # shellcheck disable=SC2046 # the lists are single words
    install_packages $(preset_lists "$preset")
    build "$preset"
    ;;
  package)
    # The release build without tests, every installed file, then cpack's DEB generator.
    [ $# -eq 0 ] || die "usage: ./run.sh package (no arguments)"
    install_packages package
    build package
    rm -f build/package/officebot_*.deb
    (cd build/package && cpack --config CPackConfig.cmake >/dev/null)
    deb=$(ls build/package/officebot_*.deb)
    echo "run.sh: $deb ($(du -k "$deb" | cut -f1) kB)" >&2
    dpkg-deb -f "$deb" Package Version Architecture Depends
    ;;
  fuzz)
    seconds=${1:-60}
    [[ "$seconds" =~ ^[1-9][0-9]*$ ]] || die "usage: ./run.sh fuzz [SECONDS] (seconds per target)"
    install_packages fuzz
    build fuzz
    fuzz "$seconds"
    ;;
  *) die "unknown job '$job' (expected main, test, asan, build, package or fuzz)" ;;
esac
