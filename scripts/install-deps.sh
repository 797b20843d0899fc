#!/usr/bin/env bash
# Installs the Debian packages ajar builds against, only those missing (idempotent).
# Usage: scripts/install-deps.sh   (as root, or with sudo on PATH)
set -euo pipefail

packages=(
  build-essential cmake
  libbullet-dev libeigen3-dev libfcl-dev libompl-dev liburdfdom-dev libtinyxml-dev
  libassimp-dev                              # collision meshes (STL, OBJ, DAE) in URDFs
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib python3-numpy   # the plots of `ajar plot quality` and `ajar tune-zone`
  python3-dev pybind11-dev python3-pybind11 python3-pytest   # the Python package (python/) and its tests
  chromium                                   # the end-to-end test of `ajar replay` (tests/replay/)
  slurm-wlm munge                            # the Slurm job array test (scripts/slurm_single_node.sh)
)
# `ajar replay`'s viewer is bundled with npm packages (bench/replay/package-lock.json): Node.js and
# npm, asked for by command, not by package, so that a Node.js from elsewhere (NodeSource's, whose
# nodejs package carries npm and conflicts with Debian's npm) counts.
command -v node >/dev/null 2>&1 || packages+=(nodejs)
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
