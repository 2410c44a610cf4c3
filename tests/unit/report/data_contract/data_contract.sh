#!/usr/bin/env bash
# The report's data contract (docs/report-data.md) against what the C++ writes and what page.js
# reads: report_data_cases writes the data of databases that fill every section, then
# check_data_contract.js checks it and page.js with TypeScript.
#   data_contract.sh REPORT_DATA_CASES SOURCE_DIR WORK_FOLDER
set -euo pipefail
cases=$1 source_dir=$2 work=$3
# Debian's node modules (typescript): where Debian's nodejs looks, and nodesource's does not.
export NODE_PATH=/usr/share/nodejs:/usr/lib/nodejs${NODE_PATH:+:$NODE_PATH}
install="(cluster/install-debian-deps.sh)"
command -v node >/dev/null || { echo "node is not installed $install"; exit 1; }
node -e 'require("typescript")' 2>/dev/null ||
    { echo "TypeScript is not installed: Debian's node-typescript $install"; exit 1; }
rm -rf "$work"
"$cases" "$work" >"$work.cases"
mapfile -t written <"$work.cases"
node "$source_dir/tests/unit/report/data_contract/check_data_contract.js" \
    "$source_dir/docs/report-data.md" "$source_dir/src/report/page.js" "${written[@]}"
