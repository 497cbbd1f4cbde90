#!/usr/bin/env bash
# Writes requirements/pyX.Y.txt for each Python version given (default: all supported): the
# exact, hashed set of packages `make setup` installs with `pip install --require-hashes`.
# For Linux x86_64 with glibc 2.35 or newer (open3d's wheels need it). A version already in a
# lock is kept while pyproject.toml's ranges allow it; UPGRADE=1 moves everything to the newest.
# Needs uv (`pip install uv`); run it where the CPU torch wheel for Python 3.11 is in a
# --find-links folder (FIND_LINKS, default /opt/wheels), or the 3.11 lock gets PyPI's CUDA torch.
set -euo pipefail
cd "$(dirname "$0")/.."
UV=${UV:-uv}
FIND_LINKS=${FIND_LINKS:-/opt/wheels}
extra=()
[ -d "$FIND_LINKS" ] && extra+=(--find-links "$FIND_LINKS")
[ "${UPGRADE:-0}" = 1 ] && extra+=(--upgrade)
for v in ${@:-3.10 3.11 3.12 3.13}; do
  "$UV" pip compile pyproject.toml requirements/build.in --extra dev --extra hardware -c requirements/pins.txt \
    --python-version "$v" --python-platform x86_64-manylinux_2_35 --generate-hashes \
    --custom-compile-command "requirements/compile.sh $v" --quiet "${extra[@]}" \
    -o "requirements/py$v.txt"
  echo "requirements/py$v.txt"
done
