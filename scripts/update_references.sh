#!/usr/bin/env bash
# Regenerates the reference tables in docs/ from the code (between their markers): the config
# keys (docs/config.md), the timeseries columns and the joints (docs/outputs.md). Run after adding
# a key, a column or a joint; tests/experiment/references_test.cpp fails until the docs match.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/armswing}

# Replaces the lines between "<!-- NAME: ..." and "<!-- end of NAME -->" in FILE with stdin.
fill() {
  local file=$1 name=$2 table
  table=$(cat)
  TABLE="$table" python3 - "$file" "$name" << 'PY'
import os, re, sys
path, name = sys.argv[1], sys.argv[2]
text = open(path).read()
pattern = re.compile(r'(<!-- ' + re.escape(name) + r':[^\n]*-->\n).*?(<!-- end of ' + re.escape(name) + r' -->)', re.S)
if not pattern.search(text):
    sys.exit(f"{path}: no markers for '{name}'")
text = pattern.sub(lambda m: m.group(1) + os.environ['TABLE'] + '\n' + m.group(2), text)
open(path, 'w').write(text)
PY
}
"$bin" reference config | fill docs/config.md "config keys"
"$bin" reference columns | fill docs/outputs.md "timeseries columns"
"$bin" reference joints | fill docs/outputs.md "joints"
echo "docs/config.md and docs/outputs.md regenerated"
