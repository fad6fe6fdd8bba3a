#!/usr/bin/env bash
# scripts/fetch-data.sh on local copies (CI has no internet): a manifest of files made here, a
# source tree with one of them altered; the good files land in the layout, the altered one is
# refused by its checksum and named, a second run keeps what is verified, --check tells both.
# With PORCA_DATA_DIR set (a local copy of the real data sets), the committed manifest is checked
# against it too. Usage: fetch_data_test.sh SOURCE_DIR
set -euo pipefail
src="$1"
fetch="$src/scripts/fetch-data.sh"
work="$(mktemp -d)"; trap 'rm -rf "$work"' EXIT
mkdir -p "$work/src/eth" "$work/src/dut"
printf '10\t1\t0.5\t2.0\n' > "$work/src/eth/biwi_eth.txt"
printf 'id,frame,label,x_est,y_est,vx_est,vy_est\n1,1,ped,0,0,0,0\n' > "$work/src/dut/a_traj_ped_filtered.csv"
{
  echo "# a test manifest"
  echo "$(sha256sum "$work/src/eth/biwi_eth.txt" | cut -d' ' -f1)  eth/biwi_eth.txt  o/r@c:p1"
  echo "$(sha256sum "$work/src/dut/a_traj_ped_filtered.csv" | cut -d' ' -f1)  dut/a_traj_ped_filtered.csv  o/r@c:p2"
} > "$work/list.txt"
"$fetch" "$work/out" --from "$work/src" --list "$work/list.txt"
cmp "$work/src/eth/biwi_eth.txt" "$work/out/eth/biwi_eth.txt"
cmp "$work/src/dut/a_traj_ped_filtered.csv" "$work/out/dut/a_traj_ped_filtered.csv"
"$fetch" "$work/out" --check --list "$work/list.txt" | grep -q "2 files verified (0 new)"

echo "changed" >> "$work/src/dut/a_traj_ped_filtered.csv"
rm "$work/out/dut/a_traj_ped_filtered.csv"
if "$fetch" "$work/out" --from "$work/src" --list "$work/list.txt" 2> "$work/err"; then
  echo "FAIL: an altered file was accepted"; exit 1
fi
grep -q "dut/a_traj_ped_filtered.csv: sha256" "$work/err" || { echo "FAIL: not named: $(cat "$work/err")"; exit 1; }
[ ! -e "$work/out/dut/a_traj_ped_filtered.csv" ] || { echo "FAIL: an altered file was kept"; exit 1; }
ls "$work/out/dut" | grep -q . && { echo "FAIL: a temporary was left: $(ls "$work/out/dut")"; exit 1; }
if "$fetch" "$work/out" --check --list "$work/list.txt" 2> /dev/null; then echo "FAIL: --check passed a missing file"; exit 1; fi
printf 'abc  /etc/passwd  o/r@c:p\n' > "$work/evil.txt"
if "$fetch" "$work/out" --from "$work/src" --list "$work/evil.txt" 2> /dev/null; then echo "FAIL: an absolute path"; exit 1; fi

# The committed manifest: well formed (96 files, each a pinned commit), and true of real copies.
n=$(grep -cv '^#' "$src/scripts/data-files.txt")
bad=$(grep -v '^#' "$src/scripts/data-files.txt" | grep -Evc '^[0-9a-f]{64}  [^ /][^ ]*  [^ @]+/[^ @]+@[0-9a-f]{40}:[^ ]+$' || true)
[ "$bad" = 0 ] || { echo "FAIL: $bad malformed manifest lines"; exit 1; }
[ "$n" -ge 90 ] || { echo "FAIL: only $n files in the manifest"; exit 1; }
if [ -n "${PORCA_DATA_DIR:-}" ]; then "$fetch" "$PORCA_DATA_DIR" --check; fi
echo "fetch_data_test: ok"
