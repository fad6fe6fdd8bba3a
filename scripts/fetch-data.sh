#!/usr/bin/env bash
# Fetches the recorded-pedestrian data sets (docs/DATA.md) into DIR, in the layout porca predict
# and porca import read, each file from its authors' repository at a pinned commit, each checked
# against its SHA-256 in scripts/data-files.txt before it is kept. Files already in DIR with the
# right checksum are kept as they are; a download that does not match is removed and reported.
#
#   scripts/fetch-data.sh DIR                 # download (needs internet: raw.githubusercontent.com)
#   scripts/fetch-data.sh DIR --from SRC      # copy from a local tree of the same layout, checked
#   scripts/fetch-data.sh DIR --check         # only check what DIR holds
# Options: --list FILE (another manifest: "SHA256  PATH  OWNER/REPO@COMMIT:REPO_PATH" per line).
# Exit status: 0 every file present and verified; 1 a file missing or not matching (named).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
list="$here/data-files.txt"
dir=""; from=""; check_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --from) from="${2:?--from needs a directory}"; shift 2 ;;
    --list) list="${2:?--list needs a file}"; shift 2 ;;
    --check) check_only=1; shift ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    -*) echo "fetch-data: unknown option $1" >&2; exit 2 ;;
    *) [ -z "$dir" ] || { echo "fetch-data: one DIR only" >&2; exit 2; }; dir="$1"; shift ;;
  esac
done
[ -n "$dir" ] || { echo "usage: scripts/fetch-data.sh DIR [--from SRC | --check] [--list FILE]" >&2; exit 2; }
[ -f "$list" ] || { echo "fetch-data: $list: no such manifest" >&2; exit 2; }
sha() { sha256sum "$1" | cut -d' ' -f1; }

ok=0; got=0; bad=0
while read -r want path source; do
  [ -n "$want" ] && [ "${want:0:1}" != "#" ] || continue
  case "$path" in /*|*..*) echo "fetch-data: $list: unsafe path '$path'" >&2; exit 2 ;; esac
  target="$dir/$path"
  if [ -f "$target" ] && [ "$(sha "$target")" = "$want" ]; then ok=$((ok + 1)); continue; fi
  if [ "$check_only" = 1 ]; then
    echo "fetch-data: $target: missing or changed (expected sha256 $want)" >&2; bad=$((bad + 1)); continue
  fi
  mkdir -p "$(dirname "$target")"
  tmp="$(mktemp "$target.XXXXXX")"
  if [ -n "$from" ]; then
    cp -- "$from/$path" "$tmp" 2>/dev/null || { rm -f "$tmp"; echo "fetch-data: $from/$path: not found" >&2; bad=$((bad + 1)); continue; }
  else
    repo="${source%%@*}"; rest="${source#*@}"; commit="${rest%%:*}"; rpath="${rest#*:}"
    url="https://raw.githubusercontent.com/$repo/$commit/$rpath"
    curl -fsSL --retry 2 -o "$tmp" "$url" || { rm -f "$tmp"; echo "fetch-data: $url: download failed" >&2; bad=$((bad + 1)); continue; }
  fi
  have="$(sha "$tmp")"
  if [ "$have" != "$want" ]; then
    rm -f "$tmp"
    echo "fetch-data: $path: sha256 $have, expected $want (from ${from:-$source}); not kept" >&2
    bad=$((bad + 1)); continue
  fi
  mv -f -- "$tmp" "$target"
  got=$((got + 1))
done < "$list"
echo "fetch-data: $dir: $((ok + got)) files verified ($got new), $bad missing or not matching"
[ "$bad" = 0 ]
