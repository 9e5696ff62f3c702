#!/usr/bin/env bash
# Checks that the folders of core/ form the dependency graph the README draws: every
# `#include "folder/..."` in core/<folder>/ names the folder itself or one it may use, and core
# includes no Qt, VTK, ui/ or app/ header; and that the feature folders of ui/ do the same
# among themselves (`#include "ui/folder/..."`). Prints every upward edge and exits 1 if there
# is one.
#
#     scripts/check-layers.sh          # the check (CI runs it)
#     scripts/check-layers.sh --graph  # the folder graph actually found, one edge a line
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
cd core

# What each folder may include besides itself. Lower layers first; keep in step with the README.
declare -A allowed=(
  [model]=""
  [search]=""
  [kinematics]="model"
  [dynamics]="model kinematics"
  [indices]="model kinematics dynamics"
  [ik]="model kinematics search"
  [analysis]="model kinematics dynamics indices search ik"
  [design]="model kinematics dynamics indices search ik analysis workspace trajectory drive"
  [project]="model kinematics dynamics indices search ik analysis design workspace trajectory drive"
  [io]="model kinematics dynamics indices search ik analysis design workspace trajectory drive project"
  [urdf]="model kinematics dynamics project io"
  [symbolic]="model kinematics project io"
  [workspace]="model kinematics dynamics indices search ik"
  [trajectory]="model kinematics dynamics indices search ik analysis"
  [drive]="model kinematics dynamics indices search ik analysis trajectory"
  [campaign]="model kinematics dynamics indices search ik analysis design workspace trajectory drive project io"
)

graph=0
[ "${1:-}" = "--graph" ] && graph=1
bad=0
declare -A edges=()

# check TREE PREFIX TABLE: every folder of the current directory (the tree TREE, "core" or
# "ui") is in the associative array named TABLE, and its `#include "PREFIXfolder/..."` name
# itself or a folder TABLE allows it.
check() {
  local tree=$1 prefix=$2
  local -n table=$3
  local dir folder hit file rest line target
  for dir in */; do
    folder=${dir%/}
    if [ -z "${table[$folder]+set}" ]; then
      echo "$tree/$folder: a folder the layer table of scripts/check-layers.sh does not know" >&2
      bad=1
      continue
    fi
    while IFS= read -r hit; do
      file=${hit%%:*}
      rest=${hit#*:}
      line=${rest%%:*}
      target=$(sed -E "s/^[0-9]+:[[:space:]]*#[[:space:]]*include[[:space:]]+\"${prefix//\//\\/}([^/\"]+)\\/.*/\\1/" <<<"$rest")
      [ "$target" = "$folder" ] && continue
      edges["$prefix$folder -> $prefix$target"]=1
      case " ${table[$folder]} " in
      *" $target "*) ;;
      *)
        echo "$tree/$file:$line: $prefix$folder/ includes $prefix$target/, which it may not use" >&2
        bad=1
        ;;
      esac
    done < <(grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]+\"$prefix[^/\"]+/" "$folder" || true)
  done
}
check core "" allowed

# No Qt, VTK or front-end header anywhere in core.
if grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"](Q[A-Za-z]+|qt[a-z]*/|vtk|ui/|app/)' . >&2; then
  echo "core/ includes a Qt, VTK, ui/ or app/ header (above)" >&2
  bad=1
fi

# The feature folders of ui/: what each may include of ui/ besides itself.
declare -A uiAllowed=(
  [common]=""
  [view3d]="common"
  [robot]="common"
  [analysis]="common robot"
  [design]="common analysis"
  [trajectory]="common"
  [drives]="common trajectory"
  [workspace]="common view3d"
  [window]="common view3d robot analysis design trajectory drives workspace"
)
cd "$root/ui"
check ui "ui/" uiAllowed
# Every ui source is in a feature folder.
if ls ./*.cpp ./*.hpp >/dev/null 2>&1; then
  echo "ui/: sources outside the feature folders: $(ls ./*.cpp ./*.hpp | tr '\n' ' ')" >&2
  bad=1
fi

if [ "$graph" = 1 ]; then
  for e in "${!edges[@]}"; do echo "$e"; done | sort
fi
if [ "$bad" = 0 ]; then
  echo "check-layers: the folders of core/ and of ui/ form the documented graphs (no upward include)"
fi
exit "$bad"
