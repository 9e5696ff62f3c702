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
for dir in */; do
  folder=${dir%/}
  if [ -z "${allowed[$folder]+set}" ]; then
    echo "core/$folder: a folder the layer table of scripts/check-layers.sh does not know" >&2
    bad=1
    continue
  fi
  while IFS= read -r hit; do
    file=${hit%%:*}
    rest=${hit#*:}
    line=${rest%%:*}
    target=$(sed -E 's/^[0-9]+:[[:space:]]*#[[:space:]]*include[[:space:]]+"([^/"]+)\/.*/\1/' <<<"$rest")
    [ "$target" = "$folder" ] && continue
    edges["$folder -> $target"]=1
    case " ${allowed[$folder]} " in
    *" $target "*) ;;
    *)
      echo "core/$file:$line: $folder/ includes $target/, which it may not use" >&2
      bad=1
      ;;
    esac
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]+"[^/"]+/' "$folder" || true)
done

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
  [trajectory]="common view3d"
  [drives]="common trajectory"
  [workspace]="common view3d"
  [window]="common view3d robot analysis design trajectory drives workspace"
)
cd "$root/ui"
for dir in */; do
  folder=${dir%/}
  if [ -z "${uiAllowed[$folder]+set}" ]; then
    echo "ui/$folder: a folder the ui layer table of scripts/check-layers.sh does not know" >&2
    bad=1
    continue
  fi
  while IFS= read -r hit; do
    file=${hit%%:*}
    rest=${hit#*:}
    line=${rest%%:*}
    target=$(sed -E 's/^[0-9]+:[[:space:]]*#[[:space:]]*include[[:space:]]+"ui\/([^/"]+)\/.*/\1/' <<<"$rest")
    [ "$target" = "$folder" ] && continue
    edges["ui/$folder -> ui/$target"]=1
    case " ${uiAllowed[$folder]} " in
    *" $target "*) ;;
    *)
      echo "ui/$file:$line: ui/$folder/ includes ui/$target/, which it may not use" >&2
      bad=1
      ;;
    esac
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]+"ui/[^/"]+/' "$folder" || true)
done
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
