#!/usr/bin/env bash
# Rebuilds graspkit_viewer.js, the one script every --scene OUT.html carries inline: viewer.js and three.js
# (npm, versions pinned in package-lock.json) bundled and minified by esbuild. The C++ build never runs this; the
# bundle is kept in the repository (three.js is MIT: LICENSE-three.txt, and the bundle's closing comment).
set -euo pipefail
cd "$(dirname "$0")"
npm ci --no-audit --no-fund
npm run build
