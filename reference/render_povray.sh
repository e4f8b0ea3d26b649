#!/usr/bin/env bash
# Renders every reference/scenes/*.pov with the real POV-Ray 3.7 into an output
# folder (default: build/reference/povray under the repository root), at
# 320x240, twice per scene:
#   <name>.png     -A                      (one sample per pixel: the sharp reference)
#   <name>_aa.png  +A0.3 +AM1 +R3 -J       (adaptive antialiasing, no jitter)
# checker_mirror.pov is rendered once per trace depth with Declare=Depth=N,
# N = 1..6, as checker_mirror_dN.png / checker_mirror_dN_aa.png.
# POV-Ray's wall time per render goes to <out>/povray_times.csv (name,mode,seconds)
# and its console output to <out>/logs/. Re-running overwrites everything.
#
# Usage: reference/render_povray.sh [OUTPUT_DIR]
set -euo pipefail

script_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo_root="$(cd "${script_dir}/.." && pwd)"
scene_dir="${script_dir}/scenes"
out_dir="${1:-${repo_root}/build/reference/povray}"

width=320
height=240
depths=(1 2 3 4 5 6)  # checker_mirror variants

povray_bin="${POVRAY:-povray}"
if ! command -v "${povray_bin}" >/dev/null 2>&1; then
  echo "render_povray.sh: error: '${povray_bin}' not found on PATH." >&2
  echo "  Install POV-Ray 3.7 (Debian: apt-get install povray povray-includes)," >&2
  echo "  or point POVRAY at the binary." >&2
  exit 2
fi

shopt -s nullglob
scenes=("${scene_dir}"/*.pov)
if [ ${#scenes[@]} -eq 0 ]; then
  echo "render_povray.sh: error: no .pov files in ${scene_dir}" >&2
  exit 2
fi

mkdir -p "${out_dir}/logs"
out_dir="$(cd "${out_dir}" && pwd)"
csv_tmp="$(mktemp "${out_dir}/.povray_times.XXXXXX")"
trap 'rm -f "${csv_tmp}"' EXIT
echo "name,mode,seconds" >"${csv_tmp}"

# POV-Ray does not search the scene's folder for includes, so run from there.
cd "${scene_dir}"

common=(-D -V +FN8 "+W${width}" "+H${height}")

# render NAME MODE SCENE_FILE [EXTRA_OPTIONS...]
render() {
  local name="$1" mode="$2" pov="$3"
  shift 3
  local file="${name}.png" aa=(-A)
  if [ "${mode}" = "aa" ]; then
    file="${name}_aa.png"
    aa=(+A0.3 +AM1 +R3 -J)
  fi
  local log="${out_dir}/logs/${name}_${mode}.log"
  local start end
  start="$(date +%s.%N)"
  if ! "${povray_bin}" "${common[@]}" "${aa[@]}" "$@" "+I${pov}" "+O${out_dir}/${file}" \
    >"${log}" 2>&1; then
    echo "render_povray.sh: error: POV-Ray failed on ${pov} (${mode}); last lines of ${log}:" >&2
    tail -n 20 "${log}" >&2
    exit 1
  fi
  end="$(date +%s.%N)"
  if [ ! -s "${out_dir}/${file}" ]; then
    echo "render_povray.sh: error: POV-Ray wrote no ${file}; see ${log}" >&2
    exit 1
  fi
  awk -v n="${name}" -v m="${mode}" -v s="${start}" -v e="${end}" \
    'BEGIN { printf "%s,%s,%.3f\n", n, m, e - s }' >>"${csv_tmp}"
}

count=0
for pov_path in "${scenes[@]}"; do
  pov="$(basename "${pov_path}")"
  stem="${pov%.pov}"
  if [ "${stem}" = "checker_mirror" ]; then
    for d in "${depths[@]}"; do
      for mode in noaa aa; do
        render "${stem}_d${d}" "${mode}" "${pov}" "Declare=Depth=${d}"
        count=$((count + 1))
      done
    done
  else
    for mode in noaa aa; do
      render "${stem}" "${mode}" "${pov}"
      count=$((count + 1))
    done
  fi
done

mv "${csv_tmp}" "${out_dir}/povray_times.csv"
trap - EXIT
total="$(awk -F, 'NR > 1 { t += $3 } END { printf "%.2f", t }' "${out_dir}/povray_times.csv")"
echo "render_povray.sh: ${count} POV-Ray renders in ${total} s -> ${out_dir}"
