#!/usr/bin/env bash
# The code-size rule of the developers' guide: no file in src/ over 500 lines and no function in
# src/ or include/ over 80 lines (generated code lives in the build tree, not here). Function
# extents come from universal-ctags (start and end line of every C++ function definition,
# in-class bodies included). Before measuring the tree, the check proves on a made-up file that
# it sees an 81-line function and a 501-line file, so a changed ctags cannot make it pass blindly.
# Usage: test/shell/code_size_check.sh [REPO_ROOT]   (default: this repository)
# Exceptions: ALLOWED below, "path:function" of code another owner is splitting; keep it empty.
set -euo pipefail
repo=$(cd "${1:-$(dirname "${BASH_SOURCE[0]}")/../..}" && pwd)
max_file=500 max_function=80
ALLOWED=()
command -v ctags >/dev/null && ctags --version | grep -q "Universal Ctags" ||
  { echo "code_size_check: universal-ctags is missing (launch_scripts/install_deps.sh)"; exit 2; }

# Prints "LINES FILE:LINE NAME" for every function longer than max_function in the files given.
long_functions() {
  ctags -x --_xformat='%{line} %{end} %{input} %{scope}::%{name}' --kinds-C++=f \
    --language-force=C++ "$@" | awk -v max="$max_function" \
    '$2 != "-" && $2 - $1 + 1 > max { print $2 - $1 + 1, $3 ":" $1, $4 }' |
    sed -E 's/__anon[0-9a-f]+:://g'  # anonymous namespaces: ctags names them by a hash
}
# Prints "LINES FILE" for every file longer than max_file.
long_files() {
  for f in "$@"; do
    n=$(wc -l < "$f")
    [ "$n" -le "$max_file" ] || echo "$n $f"
  done
}

# Self-test on files whose answer is known.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
{
  echo "namespace dtpp {"
  echo "struct S {"
  echo "  int inClass() {"
  for i in $(seq 1 79); do echo "    ++x_;"; done
  echo "  }"
  echo "  int x_ = 0;"
  echo "};"
  echo "int shortOne() { return 1; }"
  echo "}  // namespace dtpp"
} > "$tmp/probe.cpp"
for i in $(seq 1 492); do echo "int v$i = $i;"; done >> "$tmp/probe.cpp"
probe_fn=$(long_functions "$tmp/probe.cpp")
probe_file=$(long_files "$tmp/probe.cpp")
if [ "$probe_fn" != "81 $tmp/probe.cpp:3 dtpp::S::inClass" ] || [ -z "$probe_file" ]; then
  echo "code_size_check: the self-test failed (functions: '$probe_fn', files: '$probe_file')"
  exit 2
fi

cd "$repo"
mapfile -t sources < <(find src include -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) | sort)
mapfile -t src_files < <(printf '%s\n' "${sources[@]}" | grep '^src/')
fail=0
while read -r line; do
  [ -n "$line" ] || continue
  echo "file over $max_file lines: $line"
  fail=1
done < <(long_files "${src_files[@]}")
while read -r n where name; do
  [ -n "${n:-}" ] || continue
  key="${where%%:*}:$name"
  allowed=0
  for a in "${ALLOWED[@]}"; do [ "$a" = "$key" ] && allowed=1; done
  if [ "$allowed" -eq 1 ]; then
    echo "allowed for now: $n lines: $where $name"
  else
    echo "function over $max_function lines: $n lines: $where $name"
    fail=1
  fi
done < <(long_functions "${sources[@]}")
echo "code_size_check: ${#src_files[@]} files in src/, ${#sources[@]} in src/ and include/"
[ "$fail" -eq 0 ] && echo "code_size_check: passed" || echo "code_size_check: FAILED"
exit "$fail"
