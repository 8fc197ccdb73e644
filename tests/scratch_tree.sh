# Sourced by the one-file tests (one_file_baseline.sh, one_file_dispersion.sh): the scratch copy of a
# git work tree that a build adding one file starts from.
#   scratch_tree NAME SRC_ROOT WORK_DIR
# Sets src_root (SRC_ROOT, absolute), work (WORK_DIR, absolute), src (WORK_DIR/src) and build
# (src/build); removes src, refused unless the marker WORK_DIR/.NAME says an earlier run made it,
# and copies into it the tracked and untracked-but-not-ignored files of SRC_ROOT (so no build/).
# Refusals go through the caller's die.
scratch_tree() {
  local name=$1 root=$2 dir=$3 top
  [[ -d $root ]] || die "SRC_ROOT '$root' is not a directory"
  src_root=$(cd "$root" && pwd -P)
  top=$(git -C "$src_root" rev-parse --show-toplevel 2>/dev/null) || die "SRC_ROOT '$root' is not a git work tree"
  [[ $(cd "$top" && pwd -P) == "$src_root" ]] || die "SRC_ROOT '$root' is not the top of its git work tree ($top)"
  mkdir -p "$dir"
  work=$(cd "$dir" && pwd -P)
  case "$src_root/" in "$work/src/"*) die "SRC_ROOT '$root' lies in WORK_DIR/src, which this script removes" ;; esac
  case "$work/" in "$src_root/"*)
    git -C "$src_root" check-ignore -q "$work" || die "WORK_DIR '$dir' lies in SRC_ROOT and is not git-ignored" ;;
  esac
  src=$work/src build=$work/src/build
  [[ ! -e $src || -e $work/.$name ]] || die "$src exists but was not made by this script; remove it yourself"
  touch "$work/.$name"
  echo "== copy the files git knows from $src_root to $src"
  rm -rf "$src"
  mkdir -p "$src"
  git -C "$src_root" ls-files -z --cached --others --exclude-standard |
    (cd "$src_root" && while IFS= read -r -d '' f; do
       if [[ -e $f || -L $f ]]; then printf '%s\0' "$f"; fi
     done) |
    tar -C "$src_root" --null --no-recursion -T - -cf - | tar -C "$src" -xf - || die "copying failed"
}
