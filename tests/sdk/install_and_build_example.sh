#!/usr/bin/env bash
# The plugin SDK end to end, as an outside author uses it:
#   1. cmake --install the main build into a fresh prefix;
#   2. compile every installed header on its own (tests/sdk/installed_headers: one translation
#      unit per header, against the prefix alone), after checking that the installed headers
#      are exactly core/api, core/plugin and the SDK's;
#   3. configure and build plugins/example against that prefix alone (fresh cmake, own build dir);
#   4. run the example's unit tests;
#   5. list the plugin's types (one of every kind) with the installed strand
#      (STRAND_PLUGIN_PATH) and run plugins/example/scenarios/example.yaml (element, controller)
#      and every_kind.yaml (load, function, constraint, integrator) with their plugins.paths
#      pointed at the example's build (exit code 0: each ran and its checks passed).
# Usage: install_and_build_example.sh MAIN_BUILD_DIR SOURCE_DIR WORK_DIR [GENERATOR [CXX_COMPILER
#        [-DVAR=VALUE...]]]
# The -D arguments go to the example's configure: the main build's build type, flags and
# compiler launcher, so that the example is compiled (and, for a sanitizer build, linked) the
# same way.
set -euo pipefail

main_build=$1
source_dir=$2
work=$3
generator=${4:-Ninja}
compiler=${5:-c++}
shift $(( $# < 5 ? $# : 5 ))
configure_args=("$@")

prefix=$work/prefix
example_build=$work/example-build
headers_build=$work/headers-build
run_dir=$work/run
rm -rf "$work"
mkdir -p "$work"

step() { printf '\n== %s\n' "$*"; }
fail() { printf 'FAIL: %s\n' "$*" >&2; exit 1; }

step "install $main_build into $prefix"
cmake --install "$main_build" --prefix "$prefix" >"$work/install.log"
for f in bin/strand lib/libstrand_core.so lib/libstrand_testing.a lib/strand/plugins/strand_plugin_svq_beam2d.so \
         include/strand/core/api/element.hpp include/strand/core/api/equations.hpp include/strand/core/plugin/plugin_api.hpp include/strand/sdk/testing.hpp \
         lib/cmake/strand/strandConfig.cmake lib/cmake/strand/strandConfigVersion.cmake lib/cmake/strand/strandTargets.cmake; do
  [[ -e $prefix/$f ]] || fail "not installed: $f"
done
# Installed binaries find the installed core by relative RPATHs, never through the build tree.
for f in "$prefix/bin/strand" "$prefix"/lib/strand/plugins/*.so; do
  runpath=$(readelf -d "$f" | grep -E 'RUNPATH|RPATH' || true)
  [[ $runpath == *'$ORIGIN'* ]] || fail "$f has no \$ORIGIN-relative RUNPATH: $runpath"
  [[ $runpath != *"$main_build"* ]] || fail "$f still points into the build tree: $runpath"
done

step "every installed header compiles on its own"
# The installed headers are exactly the SDK: core/api, core/plugin and the SDK's sdk/*.hpp.
installed_headers=$(cd "$prefix/include/strand" && find . -type f | sed 's|^\./||' | sort)
expected_headers=$( { (cd "$source_dir" && ls core/api/*.hpp core/plugin/*.hpp)
                      (cd "$source_dir/plugins/sdk/include" && ls sdk/*.hpp); } | sort)
[[ $installed_headers == "$expected_headers" ]] ||
  fail "installed headers differ from core/api, core/plugin and sdk: $(diff <(echo "$expected_headers") <(echo "$installed_headers") || true)"
env -u CMAKE_PREFIX_PATH \
  cmake -S "$source_dir/tests/sdk/installed_headers" -B "$headers_build" -G "$generator" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$compiler" "${configure_args[@]}" \
    -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_COMPILE_WARNING_AS_ERROR=ON >"$work/headers-configure.log" ||
  { cat "$work/headers-configure.log"; fail "configuring the header check"; }
grep -E '^-- (core|sdk)' "$work/headers-configure.log"
cmake --build "$headers_build" -j 2 >"$work/headers-build.log" ||
  { cat "$work/headers-build.log"; fail "an installed header does not compile on its own"; }

step "configure and build plugins/example against $prefix"
env -u CMAKE_PREFIX_PATH -u STRAND_PLUGIN_PATH \
  cmake -S "$source_dir/plugins/example" -B "$example_build" -G "$generator" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$compiler" "${configure_args[@]}" \
    -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_COMPILE_WARNING_AS_ERROR=ON >"$work/configure.log" ||
  { cat "$work/configure.log"; fail "configuring the example"; }
cmake --build "$example_build" -j 2 >"$work/build.log" || { cat "$work/build.log"; fail "building the example"; }
[[ -f $example_build/strand_plugin_example.so ]] || fail "the plugin is not at the top of the example's build tree"

step "the example's unit tests"
ctest --test-dir "$example_build" --output-on-failure

step "strand plugins with STRAND_PLUGIN_PATH=$example_build"
listing=$(STRAND_PLUGIN_PATH=$example_build "$prefix/bin/strand" plugins 2>&1)
for type in "element hinge_spring  (example 1.0.0)" "controller hinge_pd  (example 1.0.0)" \
            "load nodal_load  (example 1.0.0)" "constraint roller  (example 1.0.0)" \
            "function exponential_rise  (example 1.0.0)" "integrator backward_euler  (example 1.0.0)" \
            "element svq_beam2d"; do
  grep -qF "$type" <<<"$listing" || { echo "$listing"; fail "strand plugins does not list '$type'"; }
done
if grep -q warning <<<"$listing"; then echo "$listing"; fail "loading warnings"; fi

step "strand run plugins/example/scenarios/example.yaml (its plugins.paths set to the example's build)"
# A scenario's plugin directory must also be on STRAND_PLUGIN_PATH (or given with
# --allow-plugin): a scenario file alone does not make strand load code.
STRAND_PLUGIN_PATH=$example_build "$prefix/bin/strand" run "$source_dir/plugins/example/scenarios/example.yaml" \
  --out "$run_dir" --set "plugins.paths=[\"$example_build\"]"
grep -qF "\"library\": \"$example_build/strand_plugin_example.so\"" "$run_dir/run.json" ||
  fail "run.json does not record the example plugin from $example_build"

step "strand run plugins/example/scenarios/every_kind.yaml"
STRAND_PLUGIN_PATH=$example_build "$prefix/bin/strand" run "$source_dir/plugins/example/scenarios/every_kind.yaml" \
  --out "$run_dir-every-kind" --set "plugins.paths=[\"$example_build\"]"
for type in nodal_load roller exponential_rise backward_euler; do
  grep -qF "\"$type\"" "$run_dir-every-kind/run.json" || fail "run.json of every_kind.yaml does not record '$type'"
done

step "SDK example: all steps passed"
