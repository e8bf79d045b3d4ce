#!/usr/bin/env bash
# Makes `import b720` work from any directory for Debian's /usr/bin/python3: a b720.pth in the
# user's site-packages names build/python, where the build assembles the package (a rebuild
# updates it in place; `cmake --install` or the .deb install a copy instead).
set -euo pipefail
cd "$(dirname "$0")/.."
site=$(/usr/bin/python3 -c 'import site; print(site.getusersitepackages())')
mkdir -p "$site"
echo "$PWD/build/python" > "$site/b720.pth"
/usr/bin/python3 -c 'import b720' || { echo "link_python: /usr/bin/python3 cannot import b720 from $PWD/build/python" >&2; exit 1; }
echo "link_python: $site/b720.pth -> $PWD/build/python"
