#!/bin/bash
# No module includes one above it: each module's header (include/bench_mpi/<module>.hpp) and
# code (src/<module>/) include only the bench_mpi headers of the modules listed for it here.
# The lists follow DESIGN.md's order, bottom to top (results beside mpi; the recorder joins
# the two), and hold only what each module uses: the farm needs no sandbox, say. A new module
# (or a new use) is added here.
#
#   tests/module_order.sh [SOURCE_DIR]
set -u
source_dir=${1:-$(dirname "$0")/..}

declare -A may_include=(
    [records]=""
    [statistics]=""
    [comparison]="statistics"
    [sqlite]=""
    [wire]=""
    [config]=""
    [matrix]="config"
    [geometry]=""
    [problem]="config geometry"
    [planners]="config plugin"
    [run]="config matrix geometry planners problem records"
    [sandbox]="config matrix records wire run"
    [mpi]="config matrix records wire"
    [results]="records sqlite"
    [ompl_log]="records sqlite results"
    [merge]="records sqlite results"
    [study]="records sqlite"
    [suite]="statistics comparison study"
    [report]="statistics comparison study suite"
    [recorder]="config matrix records mpi results ompl_log sqlite"
    [cli]="records statistics comparison sqlite config matrix geometry problem planners run sandbox
        mpi results ompl_log merge study suite report recorder"
    [apps]="cli"
)
# Headers that are part of a module: the planner plugin interface is the planners'; the
# generated version header is everyone's.
declare -A part_of=([plugin]=planners [version]=all)

status=0
for folder in "$source_dir"/src/*/; do
    module=$(basename "$folder")
    if [[ ! -v may_include[$module] ]]; then
        echo "src/$module: not in tests/module_order.sh; add it with the modules it may include"
        status=1
        continue
    fi
    allowed=" $(echo ${may_include[$module]}) "  # one line, spaces around each name
    files=("$folder"*)
    [[ -f $source_dir/include/bench_mpi/$module.hpp ]] && files+=("$source_dir/include/bench_mpi/$module.hpp")
    while IFS=: read -r file line included; do
        [[ $included == "$module" || ${part_of[$included]:-} == all ]] && continue
        [[ ${part_of[$included]:-} == "$module" ]] && continue
        if [[ $allowed != *" $included "* ]]; then
            echo "${file#"$source_dir"/}:$line: $module includes bench_mpi/$included.hpp, not below it"
            status=1
        fi
    done < <(grep -Hno '^#include "bench_mpi/[a-z_]*\.hpp"' "${files[@]}" |
        sed -E 's|#include "bench_mpi/([a-z_]*)\.hpp"|\1|')
done
[[ $status == 0 ]] && echo "every module includes only the modules below it"
exit $status
