#!/usr/bin/env bash
# Fresh machine to pictures: installs what is missing, builds the platebif
# executable and the Python module (build/python/platebif; not the tests or
# benchmarks), traces the paper's translation scene into runs/paper_translation/
# and draws its pictures there.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh platebif platebif_python
build/platebif trace --scene scenes/paper_translation.ini --out runs/paper_translation --force --plot
