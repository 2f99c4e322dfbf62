#!/usr/bin/env bash
# Installs the build into a scratch prefix and builds examples/cpp against it three ways:
# find_package + the shared library, find_package + the static library, pkg-config. Then
# runs them and checks the values (REFERENCE-SEMANTICS §8.1 minmax-2: 9; ARIA LAB: 28), and
# imports the installed Python package if one was installed.
# usage: run.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" >"$work/install.log"

expect() {  # expect NAME OUTPUT_FILE LINE
  if ! grep -qx "$3" "$2"; then
    echo "FAIL $1: expected the line '$3' in:" >&2
    cat "$2" >&2
    exit 1
  fi
  echo "ok   $1: $3"
}

gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
cmake -S "$src/examples/cpp" -B "$work/shared" "${gen[@]}" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$work/shared" >/dev/null
"$work/shared/solve" "$src/examples/aria-lab/scenario.json" minmax >"$work/shared.out"
expect "find_package, shared" "$work/shared.out" "value: 28"
expect "find_package, shared" "$work/shared.out" "task done, cost 28"
# (ldd's output in a variable: with pipefail, grep -q closing the pipe early would fail it)
deps=$(ldd "$work/shared/solve")
if grep -q "libquasar.so" <<<"$deps"; then echo "ok   linked to libquasar.so"; else
  echo "FAIL: the shared example does not link libquasar.so" >&2; exit 1; fi

cmake -S "$src/examples/cpp" -B "$work/static" "${gen[@]}" -DCMAKE_PREFIX_PATH="$prefix" \
  -DQUASAR_USE_STATIC=ON >/dev/null
cmake --build "$work/static" >/dev/null
deps=$(ldd "$work/static/solve")
if grep -q "libquasar" <<<"$deps"; then
  echo "FAIL: the static example links a shared libquasar" >&2; exit 1; fi
"$work/static/solve" "$src/examples/tests/games/minmax-2.json" >"$work/static.out"
expect "find_package, static" "$work/static.out" "value: 9"

pcdir=$(dirname "$(find "$prefix" -name quasar.pc | head -1)")
flags=$(PKG_CONFIG_PATH="$pcdir" pkg-config --cflags --libs quasar)
libdir=$(PKG_CONFIG_PATH="$pcdir" pkg-config --variable=libdir quasar)
# shellcheck disable=SC2086
c++ "$src/examples/cpp/solve.cpp" -o "$work/pkgconfig-solve" $flags -Wl,-rpath,"$libdir"
"$work/pkgconfig-solve" "$src/examples/tests/games/minmax-2.json" coop >"$work/pkgconfig.out"
# §8.1 test_cooperative_game.py: the same world and task, cooperative value.
expect "pkg-config" "$work/pkgconfig.out" "value: 5"

# Only the public headers are installed, and each compiles on its own (so none includes a
# header that was not installed).
for h in dd/internal.hpp synth/regret_internal.hpp io/pipeline.hpp cli/commands.hpp; do
  if [ -e "$prefix/include/quasar/$h" ]; then
    echo "FAIL: a private header is installed: include/quasar/$h" >&2; exit 1; fi
done
nheaders=0
while IFS= read -r h; do
  echo "#include \"${h#"$prefix/include/quasar/"}\"" >"$work/header.cpp"
  if ! c++ -std=c++20 -fsyntax-only -I"$prefix/include/quasar" "$work/header.cpp" 2>"$work/header.log"; then
    echo "FAIL: the installed header $h does not compile on its own:" >&2
    cat "$work/header.log" >&2; exit 1; fi
  nheaders=$((nheaders + 1))
done < <(find "$prefix/include/quasar" -name '*.hpp' | sort)
[ "$nheaders" -ge 12 ] || { echo "FAIL: only $nheaders headers installed" >&2; exit 1; }
echo "ok   $nheaders public headers, each compiles on its own"

# The Python package is checked whenever the build made the module (a build without
# pybind11 or python3-dev has none, and says so at configure time).
pyinit=$(find "$prefix" -path "*/quasar/__init__.py" | head -1)
if [ -z "$pyinit" ] && [ -e "$build/python/quasar/__init__.py" ]; then
  echo "FAIL: the build has the Python module but the install has none" >&2; exit 1
fi
if [ -n "$pyinit" ]; then
  pydir=$(dirname "$(dirname "$pyinit")")
  got=$(cd "$work" && PYTHONPATH="$pydir" python3 -c \
    "import quasar, sys; print(quasar.__file__.startswith(sys.argv[1]), quasar.solve(sys.argv[2]).value)" \
    "$pydir" "$src/examples/tests/games/minmax-2.json")
  [ "$got" = "True 9" ] || { echo "FAIL installed Python package: '$got'" >&2; exit 1; }
  echo "ok   installed Python package: $got"
fi

# The installed quasar finds the domains installed beside it (not the source tree's), also
# after the prefix is moved elsewhere.
cp -a "$prefix" "$work/moved"
want="$work/moved/share/quasar/domains"
help=$(env -u QUASAR_DOMAINS_DIR "$work/moved/bin/quasar" solve --help)
if grep -qF "in $want)" <<<"$help"; then echo "ok   moved prefix: default domain in $want"; else
  echo "FAIL: the moved installed quasar does not use $want:" >&2
  grep -A3 -- "--domain" <<<"$help" >&2; exit 1; fi
env -u QUASAR_DOMAINS_DIR "$work/moved/bin/quasar" solve --problem "$src/examples/tests/games/problem.pddl" \
  --task "F(p01 & XF(p17))" --alias p01='on(b0,l1)' --alias p17='on(b1,l7)' --weight 1 \
  --objective minmax >"$work/moved.out"
# §8.1 minmax-2 through the installed default domain.
expect "moved prefix, default domain" "$work/moved.out" "value:       9 (min budget)"
