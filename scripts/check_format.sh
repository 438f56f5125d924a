#!/usr/bin/env bash
# Fails when a C++ source of the repository is not as clang-format (the project's .clang-format) writes it;
# lists those files. Needs clang-format (Debian: clang-format). `clang-format -i FILE` writes it so.
set -euo pipefail
cd "$(dirname "$0")/.."
status=0
while IFS= read -r file; do
  clang-format --dry-run -Werror "$file" >/dev/null 2>&1 || { echo "not formatted: $file"; status=1; }
done < <(git ls-files '*.cpp' '*.h' '*.hpp')
exit $status
