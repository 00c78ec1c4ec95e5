#!/usr/bin/env bash
# Fresh machine to pictures: installs what is missing, builds only the platebif
# executable (not the Python module, the tests or the benchmarks: the test
# command builds those), traces the paper's translation scene into
# runs/paper_translation/ and draws its pictures there.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_deps.sh
scripts/build.sh platebif
build/platebif trace --scene scenes/paper_translation.ini --out runs/paper_translation --force --plot
