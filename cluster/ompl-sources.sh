#!/usr/bin/env bash
# Assembles OMPL's sources, VAMP and VAMP's dependencies from bare git mirrors (those the fetch
# tool brings, or `git clone --mirror`), for cluster/build-ompl.sh on a machine without network
# (docs/install.md):
#   ompl-sources.sh MIRRORS TAG DEST
# MIRRORS holds ompl+ompl/repo, KavrakiLab+vamp/repo, KavrakiLab+nigh/repo, orlp+pdqsort/repo,
# lemire+SIMDxorshift/repo and cpm-cmake+CPM.cmake/repo. Writes DEST/ompl-TAG (external/vamp at
# the commit OMPL's tag pins) and DEST/vamp-deps (each dependency at the commit VAMP pins).
set -euo pipefail
fail() {
    echo "$0: $*" >&2
    exit 2
}
[ $# -eq 3 ] || fail "usage: $0 MIRRORS TAG DEST"
mirrors=$1 tag=$2 dest=$3
tree=$(dirname "$(realpath "$0")")/tree-from-bare.py
repo() {
    [ -d "$mirrors/$1/repo" ] || fail "$mirrors/$1/repo is missing (fetch github:${1/+//})"
    echo "$mirrors/$1/repo"
}
ompl=$(repo ompl+ompl)
src=$dest/ompl-$tag
python3 "$tree" "$ompl" "$tag" "$src"
vamp_commit=$(git --git-dir "$ompl" ls-tree "$tag" external/vamp | awk '{print $3}')
if [ -n "$vamp_commit" ]; then
    vamp=$(repo KavrakiLab+vamp)
    python3 "$tree" "$vamp" "$vamp_commit" "$src/external/vamp"
    pins=$(git --git-dir "$vamp" show "$vamp_commit:cmake/Dependencies.cmake")
    pin() { sed -n "s|.*CPMAddPackage(\"gh:$1#\([0-9a-f]*\)\").*|\1|p" <<<"$pins"; }
    python3 "$tree" "$(repo KavrakiLab+nigh)" "$(pin kavrakilab/nigh)" "$dest/vamp-deps/nigh"
    python3 "$tree" "$(repo orlp+pdqsort)" "$(pin orlp/pdqsort)" "$dest/vamp-deps/pdqsort"
    python3 "$tree" "$(repo lemire+SIMDxorshift)" "$(pin lemire/SIMDxorshift)" \
        "$dest/vamp-deps/SIMDxorshift"
    # CPM's release file is the tag's cmake/CPM.cmake with its version set; VAMP checks its hash.
    git --git-dir "$(repo cpm-cmake+CPM.cmake)" show v0.40.1:cmake/CPM.cmake |
        sed 's/^set(CURRENT_CPM_VERSION .*)$/set(CURRENT_CPM_VERSION 0.40.1)/' \
            >"$dest/vamp-deps/CPM_0.40.1.cmake"
    echo "117cbf2711572f113bab262933eb5187b08cfc06dce0714a1ee94f2183ddc3ec  $dest/vamp-deps/CPM_0.40.1.cmake" |
        sha256sum --check --quiet || fail "CPM_0.40.1.cmake is not the release's file"
fi
echo "ompl-sources: $src${vamp_commit:+ (external/vamp at ${vamp_commit:0:7}), $dest/vamp-deps}"
