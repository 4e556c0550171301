#!/usr/bin/env bash
# The compiler launcher of a build with ccache (CMakeLists.txt, MOORSIM_CCACHE): runs its arguments (ccache, the
# compiler, its flags) with every absolute path that follows -Xclang and lies below CCACHE_BASEDIR made relative to
# the working folder. ccache hashes such paths as they are (it rewrites only the options it knows, and -Xclang's
# argument is not one), and CMake passes Clang the test programs' precompiled header by -Xclang -include-pch and
# -Xclang -include with absolute paths: every test object of a clone at another path missed the cache.
# The precompiled header's own compile (-emit-pch) keeps its absolute paths, so that each clone builds its own:
# Clang's header records the absolute paths of the headers in it, and one restored from another clone's build made
# every test source compiled against it include the project's headers a second time ("redefinition" errors). Its
# test objects hash the header's sum instead (cmake/pch-sum.cmake), the same in every clone.
for a in "$@"; do
  [[ $a == -emit-pch ]] && exec "$@"
done
args=()
prev=
for a in "$@"; do
  if [[ $prev == -Xclang && -n ${CCACHE_BASEDIR:-} && $a == "$CCACHE_BASEDIR"/* ]]; then
    a=$(realpath -m --relative-to=. "$a")
  fi
  args+=("$a")
  prev=$a
done
exec "${args[@]}"
