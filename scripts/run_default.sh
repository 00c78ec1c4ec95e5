#!/usr/bin/env bash
# Fresh machine to a bifurcation diagram: installs what is missing, builds,
# and traces the paper's translation scene into runs/paper_translation/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh
build/platebif trace --scene scenes/paper_translation.ini --out runs/paper_translation --force
