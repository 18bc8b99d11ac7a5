#!/usr/bin/env bash
# The installed loopscope works on its own (make test-install; CI runs it): installed into a
# prefix that is then moved, with the source and build trees out of reach, run from another
# folder, `loopscope paper` writes the same files as the build tree's binary. Then the .deb:
# built by CPack, its Depends computed (dpkg-deb --info shows them).
#   tests/install/test-install.sh BUILD_DIR
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
work=$(realpath "$(mktemp -d "${TMPDIR:-/tmp}/loopscope-install.XXXXXX")")
trap 'rm -rf "$work"' EXIT
fail() { echo "test-install: FAIL: $*" >&2; exit 1; }
say() { echo "test-install: $*" >&2; }

# 1. Install, then move the prefix: nothing may depend on where it was installed.
cmake --install "$build" --prefix "$work/staged" > /dev/null
mv "$work/staged" "$work/prefix"
P=$work/prefix
for f in bin/loopscope lib/loopscope/loopscope-render.so share/loopscope/networks/paper86.graphml \
         share/loopscope/fonts/DejaVuSans.ttf share/loopscope/paper/table1.csv \
         share/man/man1/loopscope.1; do
  [ -f "$P/$f" ] || fail "cmake --install put no $f in the prefix"
done
grep -qx 'paper' "$P/share/man/man1/loopscope.1" ||
  fail "the man page does not list the paper subcommand"

# 2. No path into the source or build tree is compiled into what is installed.
for f in bin/loopscope lib/loopscope/loopscope-render.so; do
  if grep -qaF -e "$source_dir" -e "$build" "$P/$f"; then
    fail "$f holds a path into $source_dir or $build"
  fi
done

# 3. The installed binary's paper job, from an unrelated folder, with no LOOPSCOPE_* variable
#    and, where a private mount namespace can be had, empty folders mounted over the source and
#    build trees (the build tree may sit inside the source: then one mount hides both).
mkdir -p "$work/elsewhere"
hide='mount -t tmpfs none "$1" || exit 97
if [ -d "$2/cli" ]; then mount -t tmpfs none "$2" || exit 97; fi
[ ! -e "$1/assets" ] && [ ! -e "$2/cli" ] || exit 97
shift 2; exec "$@"'
installed=(env -u LOOPSCOPE_ASSETS -u LOOPSCOPE_RENDER_MODULE "$P/bin/loopscope" paper --out
           "$work/installed")
if unshare -rm true 2> /dev/null; then
  (cd "$work/elsewhere" && unshare -rm sh -c "$hide" sh "$source_dir" "$build" "${installed[@]}") \
    > "$work/installed.log" || fail "the installed paper job failed: $(cat "$work/installed.log")"
  say "ran the installed paper job with $source_dir and $build hidden"
else
  (cd "$work/elsewhere" && "${installed[@]}") > "$work/installed.log" ||
    fail "the installed paper job failed: $(cat "$work/installed.log")"
  say "no private mount namespace here (unshare -rm): ran with the trees in place;" \
      "step 2 showed no path into them is compiled in"
fi

# 4. The same job from the build tree; every file the same bytes. comparison.json names the
#    network it read: the prefix's share/loopscope/ against the source's assets/.
(cd "$work/elsewhere" && env -u LOOPSCOPE_ASSETS -u LOOPSCOPE_RENDER_MODULE \
  "$build/cli/loopscope" paper --out "$work/built") > /dev/null
sed -i "s|\"$P/share/loopscope/|\"$(realpath "$source_dir/assets")/|" "$work/installed/comparison.json"
# index.html's provenance names the folder each job wrote to and the checksum of each file it
# shows, comparison.json's (with its network path) among them: the same page once those are
# set aside.
for side in installed built; do
  sed "s|$work/$side|OUT|g" "$work/$side/index.html" | grep -v 'comparison\.json' \
    > "$work/$side.index.html"
  rm "$work/$side/index.html"
done
diff "$work/built.index.html" "$work/installed.index.html" ||
  fail "the installed binary's report page differs from the build tree's (above)"
(cd "$work/installed" && find . -type f | sort | xargs sha256sum) > "$work/installed.sha256"
(cd "$work/built" && find . -type f | sort | xargs sha256sum) > "$work/built.sha256"
diff "$work/built.sha256" "$work/installed.sha256" ||
  fail "the installed binary's paper job wrote other bytes than the build tree's (above)"
say "the installed paper job wrote the same $(wc -l < "$work/built.sha256") files as the build tree's"

# 5. The .deb, with its Depends.
(cd "$build" && cpack -G DEB > "$work/cpack.log") || fail "cpack: $(cat "$work/cpack.log")"
deb=$(ls "$build"/loopscope_*.deb)
depends=$(dpkg-deb --field "$deb" Depends)
say "$(basename "$deb"): Depends: $depends"
for needed in libosmesa6 libproj libpugixml libcairo2 libavcodec libstdc++6 libc6; do
  case "$depends" in *"$needed"*) ;; *) fail "Depends lacks $needed" ;; esac
done
dpkg-deb --contents "$deb" > "$work/contents"  # whole: grep -q would cut tar's pipe
grep -q ' ./usr/lib/loopscope/loopscope-render.so$' "$work/contents" ||
  fail "the .deb holds no /usr/lib/loopscope/loopscope-render.so"
say "ok"
