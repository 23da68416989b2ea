#!/usr/bin/env bash
# Fails (exit 1) if a README's generated block differs from what its writer
# writes from the stored results: the blocks
#   <!-- BEGIN generated:NAME --> ... <!-- END generated:NAME -->
# of README.md, examples/dense_channel/README, validation/README.md,
# validation/study/README.md, benchmarks/README.md, the READMEs of
# benchmarks/{stress,parallel,convergence} and fix_lbm_coupling/doc/running.md
# are rewritten in memory
# by scripts/write_generated_docs.py --check (nothing is changed) and any
# difference is printed as a diff. Runs no simulation; ctest runs it as
# docs_generated_up_to_date. After new results, or to repair a block:
#   /usr/bin/python3 scripts/write_generated_docs.py
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
py=/usr/bin/python3
[ -x "$py" ] || py=python3      # the writers need the standard library only
if "$py" "$root/scripts/write_generated_docs.py" --check; then
  echo "generated documentation: up to date"
  exit 0
fi
echo "generated documentation: a README differs from what the stored results give" \
     "(rewrite it with: $py scripts/write_generated_docs.py)" >&2
exit 1
