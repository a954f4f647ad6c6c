#!/usr/bin/env bash
# officebot's one entry point for a fresh Debian 12 machine: installs what is missing
# (the packages listed in debian-packages.txt), configures, builds, then runs a job.
#
#   ./run.sh main [ARGS...]   the main job: the paper's experiments (report in out/paper/)
#   ./run.sh test             builds the whole test suite and runs it with ctest
#   ./run.sh asan             the whole suite under the address/undefined/leak sanitizers
#   ./run.sh build PRESET     only configure and build (dev, release, asan, ci)
set -euo pipefail
cd "$(dirname "$0")"

die() { echo "run.sh: $*" >&2; exit 2; }

install_packages() {
  local wanted=() missing=()
  mapfile -t wanted < <(sed -e 's/#.*//' -e 's/[[:space:]]//g' debian-packages.txt | grep -v '^$')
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

job=${1:-}
[ -n "$job" ] || die "usage: ./run.sh main|test|build PRESET"
shift
case "$job" in
  main)
    install_packages
    build release --target officebot
    # A fresh run goes to out/paper.next and replaces out/paper only once it is complete, so an
    # interrupted run never damages the last report (--resume continues out/paper itself).
    case " $* " in
      *" --resume "*) exec build/release/app/officebot run experiments/paper.yaml --out out/paper "$@" ;;
    esac
    rm -rf out/paper.next
    build/release/app/officebot run experiments/paper.yaml --out out/paper.next "$@"
    rm -rf out/paper.prev
    [ ! -e out/paper ] || mv out/paper out/paper.prev
    mv out/paper.next out/paper
    rm -rf out/paper.prev
    echo "run.sh: report in out/paper/report.html" >&2
    ;;
  test)
    install_packages
    build ci
    exec ctest --preset ci -j "$(nproc)" "$@"
    ;;
  asan)
    # The whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer on,
    # tests/sanitizers/lsan.supp), with the 100-episode leak check that only this preset has.
    install_packages
    build asan
    exec ctest --preset asan -j "$(nproc)" "$@"
    ;;
  build)
    install_packages
    build "${1:-release}"
    ;;
  *) die "unknown job '$job' (expected main, test, asan or build)" ;;
esac
