#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The test of cmake --install (CTest install.find_package_and_run,
# tb/install/CMakeLists.txt): install a built tree into a temporary prefix,
# then use it as a user would, from outside the tree and with no
# environment variables:
#   * the layout: the tools in bin/ (and no test), PROM1's tables in
#     share/polardot/prom/ and the RTL in share/polardot/rtl/, byte for byte
#     those of rtl/, the headers, the package config;
#   * the installed polardot-sim, run from another directory without
#     POLARDOT_PROM_DIR, finds the installed tables (docs/formats.md, "Where
#     the tools find PROM1's table"): --random 1000 --seed 3 passes, and
#     examples/vectors_code.csv gives examples/vectors_code.expected.csv;
#     polardot-sim-sc runs too, every tool answers --version;
#   * tb/install/consumer/, configured with -DCMAKE_PREFIX_PATH=<prefix>:
#     find_package(polardot 0.1) finds this prefix; find-package-consumer checks
#     the golden model against docs/formats.md and the tables that
#     polardot_prom_file() names; the installed polardot_fig2, compiled by
#     Icarus with PROM_FILE from polardot_prom_file(), gives the golden
#     model's results at every width set.
# Every check runs and is reported; exit 1 if any failed.
#
#   tb/install/install_test.sh BUILD SOURCE [CMAKE CXX GENERATOR BUILD_TYPE VVP MAKE]
set -uo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
cmake="${3:-cmake}"
cxx="${4:-c++}"
generator="${5:-Unix Makefiles}"
build_type="${6:-Release}"
vvp="${7:-vvp}"
make_program="${8:-}"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/polardot-install.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/prefix"
prefix="$(cd "$tmp/prefix" && pwd -P)"  # as the tools print it (realpath)
unset POLARDOT_PROM_DIR
failures=0
say() { echo "install_test: $*"; }
fail() {
  echo "install_test: FAIL: $*" >&2
  failures=$((failures + 1))
}
# show LOG: the last lines of a log, on a failure
show() { tail -n 40 "$1" >&2; }

say "cmake --install $build --prefix $prefix"
if ! "$cmake" --install "$build" --prefix "$prefix" --config "$build_type" >"$tmp/install.log" 2>&1; then
  show "$tmp/install.log"
  fail "cmake --install failed"
  exit 1
fi

# --- the layout ---------------------------------------------------------
tools="polardot-sim polardot-sim-sc polardot-prom polardot-accuracy polardot-verify polardot-bench
       polardot-render"
for t in $tools; do
  [ -x "$prefix/bin/$t" ] || fail "bin/$t is not installed"
done
for f in "$prefix"/bin/*; do
  case "$(basename "$f")" in
    test_* | fuzz_* | example_* | *-variant-*) fail "bin/$(basename "$f"): a test is installed" ;;
  esac
done
# PROM1's tables: the same files as rtl/prom/, byte for byte.
want_tables="$(cd "$src/rtl/prom" && ls -- *.hex)"
got_tables="$(cd "$prefix/share/polardot/prom" 2>/dev/null && ls -- *.hex 2>/dev/null)"
[ "$want_tables" = "$got_tables" ] ||
  fail "share/polardot/prom/ holds [${got_tables//$'\n'/ }], rtl/prom/ [${want_tables//$'\n'/ }]"
for t in $want_tables; do
  cmp -s "$src/rtl/prom/$t" "$prefix/share/polardot/prom/$t" ||
    fail "share/polardot/prom/$t differs from rtl/prom/$t (or is missing)"
done
# The RTL and what goes with it.
n_rtl=0
for f in "$src"/rtl/*.v "$src"/rtl/*.gtkw "$src/rtl/lint.vlt" "$src/rtl/blocks.json"; do
  n_rtl=$((n_rtl + 1))
  cmp -s "$f" "$prefix/share/polardot/rtl/$(basename "$f")" ||
    fail "share/polardot/rtl/$(basename "$f") differs from rtl/ (or is missing)"
done
for f in "$src"/golden/include/polardot/*.hpp "$src"/common/include/polardot/*.hpp; do
  cmp -s "$f" "$prefix/include/polardot/$(basename "$f")" ||
    fail "include/polardot/$(basename "$f") differs from the tree's (or is missing)"
done
config="$(find "$prefix" -path '*/cmake/polardot/polardotConfig.cmake')"
[ -n "$config" ] && [ -f "$(dirname "$config")/polardotConfigVersion.cmake" ] ||
  fail "no lib/cmake/polardot/polardotConfig.cmake and polardotConfigVersion.cmake"
say "layout: $(ls "$prefix/bin" | wc -l) tools, $(echo "$got_tables" | grep -c .) tables, $n_rtl RTL files"

# --- the installed tools, from elsewhere, without POLARDOT_PROM_DIR ------
cd "$tmp"
# run NAME ARGS...: an installed tool; its stderr in $tmp/NAME.err, exit status in $rc
run() {
  local name="$1"
  shift
  "$prefix/bin/$name" "$@" 2>"$tmp/$name.err"
  rc=$?
}
run polardot-sim --random 1000 --seed 3 >/dev/null
if [ "$rc" -ne 0 ]; then
  show "$tmp/polardot-sim.err"
  fail "the installed polardot-sim --random 1000 --seed 3 exited $rc"
elif ! grep -q "PROM table.*$prefix/share/polardot/prom/polardot_cos_a12_c12.hex" "$tmp/polardot-sim.err"; then
  show "$tmp/polardot-sim.err"
  fail "the installed polardot-sim did not load share/polardot/prom/polardot_cos_a12_c12.hex"
else
  say "polardot-sim --random 1000 --seed 3: ok, $(grep 'PROM table' "$tmp/polardot-sim.err" | tr -s ' ')"
fi
run polardot-sim --input "$src/examples/vectors_code.csv" --output "$tmp/results.csv"
if [ "$rc" -ne 0 ]; then
  show "$tmp/polardot-sim.err"
  fail "the installed polardot-sim --input examples/vectors_code.csv exited $rc"
elif ! diff -u "$src/examples/vectors_code.expected.csv" "$tmp/results.csv" >&2; then
  fail "the installed polardot-sim's output differs from examples/vectors_code.expected.csv"
else
  say "polardot-sim --input examples/vectors_code.csv: equals examples/vectors_code.expected.csv"
fi
run polardot-sim-sc --random 100 --seed 3 >/dev/null
if [ "$rc" -ne 0 ]; then
  show "$tmp/polardot-sim-sc.err"
  fail "the installed polardot-sim-sc --random 100 --seed 3 exited $rc"
fi
version="$(sed -n 's/^project(polardot VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")"
for t in $tools; do
  [ -x "$prefix/bin/$t" ] || continue
  # (polardot-sim-sc: SystemC's banner comes first)
  "$prefix/bin/$t" --version 2>&1 | grep -qx "$t $version" || fail "bin/$t --version does not say '$t $version'"
done

# --- a project outside the tree: find_package(polardot) ------------------
consumer="$tmp/consumer"
args=(-S "$src/tb/install/consumer" -B "$consumer" -G "$generator" -DCMAKE_BUILD_TYPE="$build_type"
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix"
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
[ -n "$make_program" ] && args+=(-DCMAKE_MAKE_PROGRAM="$make_program")
say "consumer: cmake -DCMAKE_PREFIX_PATH=$prefix"
if ! "$cmake" "${args[@]}" >"$tmp/consumer-configure.log" 2>&1; then
  show "$tmp/consumer-configure.log"
  fail "the consumer project does not configure against the installed package"
elif ! "$cmake" --build "$consumer" --config "$build_type" -j2 >"$tmp/consumer-build.log" 2>&1; then
  show "$tmp/consumer-build.log"
  fail "the consumer project does not build against the installed package"
else
  grep -E 'warning' "$tmp/consumer-build.log" >&2 && fail "the consumer's build has warnings"
  found="$(sed -n 's/^polardot_DIR:[A-Z]*=//p' "$consumer/CMakeCache.txt")"
  [ "$found" = "$(dirname "$config")" ] || fail "find_package(polardot) found '$found', not $(dirname "$config")"
  grep -E '^-- (polardot|PROM1 table)' "$tmp/consumer-configure.log" | sed 's/^-- /install_test: consumer: /'
  if ! "$consumer/find-package-consumer"; then
    fail "find-package-consumer failed"
  fi
  n_vvp=0
  for v in "$consumer"/fig2_a*_c*.vvp; do
    [ -f "$v" ] || continue
    n_vvp=$((n_vvp + 1))
    w="$(basename "$v" .vvp)"  # fig2_a<A>_c<C>
    a="${w#fig2_a}" && a="${a%%_*}"
    c="${w##*_c}"
    if ! "$vvp" -n "$v" "+results=$tmp/$w.txt" >"$tmp/$w.log" 2>&1; then
      show "$tmp/$w.log"
      fail "vvp $w exited non-zero"
    fi
    grep -v '^VCD\|^$' "$tmp/$w.log" | grep . >&2 && fail "vvp $w printed messages"
    "$consumer/find-package-consumer" --rtl "$a" "$c" 256 "$tmp/$w.txt" ||
      fail "the installed RTL at $a/$c differs from the golden model"
  done
  # One width set per PROM1 table (the shader's bump and specular tables
  # are installed too, but are no width set).
  n_sets="$(echo "$want_tables" | grep -c '^polardot_cos_a[0-9]*_c[0-9]*\.hex$')"
  [ "$n_vvp" -eq "$n_sets" ] ||
    fail "the consumer compiled the installed RTL at $n_vvp width sets, not $n_sets (no iverilog?)"
fi

if [ "$failures" -ne 0 ]; then
  say "$failures check(s) failed"
  exit 1
fi
say "ok"
