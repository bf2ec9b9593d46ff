#!/bin/bash
# The BIDS validator on an export folder: bids-validator 1.15.0 from npm (the node CLI
# of the BIDS 1.x validator; 2.x is the Deno one), as scripts/setup-debian.sh installs it
# into ${FACESTUDY_TOOLS:-/usr/local/lib/facestudy-tools}/bids-validator-1.15.0 (nothing
# is downloaded at test time); BIDS_VALIDATOR=path/to/bids-validator names another.
# Prints "bids-validator 1.15.0: E errors, W warnings (CODE (n files), ...)" and exits 0
# when there are no errors, 1 when there are (each listed with up to three files), 77
# when the validator is not installed (1 instead in CI, CI=true, or with
# FACESTUDY_REQUIRE_REFERENCES=1: a validation that skips in CI proves nothing there).
# usage: bids_validate.sh DATASET REPORT_DIR
set -u
dataset=$1 report=$2
version=1.15.0
tools=${FACESTUDY_TOOLS:-/usr/local/lib/facestudy-tools}
validator=${BIDS_VALIDATOR:-$tools/bids-validator-$version/node_modules/.bin/bids-validator}
mkdir -p "$report"
if [ ! -x "$validator" ] || ! command -v node >/dev/null; then
  echo "bids-validator $version is not installed at $validator (scripts/setup-debian.sh installs it)"
  [ "${CI:-}" = true ] || [ "${FACESTUDY_REQUIRE_REFERENCES:-}" = 1 ] && exit 1
  exit 77
fi
timeout 300 "$validator" --json "$dataset" >"$report/report.json" 2>"$report/report.err"
python3 - "$report/report.json" "$("$validator" --version 2>/dev/null)" <<'PY'
import json, sys
try:
    issues = json.load(open(sys.argv[1]))["issues"]
except (ValueError, KeyError, OSError) as e:
    print(f"bids-validator gave no report: {e}")
    sys.exit(1)
def listed(kind):
    return ", ".join(f"{i['key']} ({len(i.get('files') or [])} files)" for i in issues[kind])
errors, warnings = issues["errors"], issues["warnings"]
line = f"bids-validator {sys.argv[2]}: {len(errors)} errors, {len(warnings)} warnings"
if warnings:
    line += f" ({listed('warnings')})"
if errors:
    line += f"; errors: {listed('errors')}"
    for i in errors:
        for f in (i.get("files") or [])[:3]:
            line += f"\n  {i['key']}: {(f.get('file') or {}).get('relativePath', '')} {f.get('evidence') or f.get('reason') or ''}"
print(line)
sys.exit(1 if errors else 0)
PY
