"""Writes every generated block of the documentation from the stored results:

    /usr/bin/python3 scripts/write_generated_docs.py [--check]

The blocks (`<!-- BEGIN generated:NAME -->` ... `<!-- END generated:NAME -->`)
of README.md and examples/dense_channel/README (scripts/write_main_job_docs.py,
from examples/dense_channel/main_job_summary.txt), validation/README.md
(validation/write_readme_tables.py, from validation/report/ and
validation/study/report_*/), validation/study/README.md
(validation/study/write_readme_tables.py, from validation/study/report_*/),
benchmarks/README.md (benchmarks/write_readme_tables.py, from
benchmarks/results/ and validation/report/), the READMEs of
benchmarks/stress, benchmarks/parallel and benchmarks/convergence (the
write_readme_tables.py beside each, from benchmarks/results/ and, for
convergence, validation/report/) and fix_lbm_coupling/doc/running.md
(scripts/write_running_docs.py, from the same). Each writer's module has a
function files() that returns {path: {NAME: text}} for the files it owns.
The scripts that store results call this
(validation/run.sh full, run_study.py --publish, benchmarks/run_all.sh and
the other benchmark drivers, scripts/main_job.sh).
--check changes nothing, prints how each file
differs and exits 1 if any does (scripts/check_generated_docs.sh, ctest
docs_generated_up_to_date). Standard library only.
"""
import importlib.util
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import generated_blocks  # noqa: E402

WRITERS = ("scripts/write_main_job_docs.py", "validation/write_readme_tables.py",
           "validation/study/write_readme_tables.py", "benchmarks/write_readme_tables.py",
           "benchmarks/stress/write_readme_tables.py", "benchmarks/parallel/write_readme_tables.py",
           "benchmarks/convergence/write_readme_tables.py", "scripts/write_running_docs.py")


def load(rel):
    spec = importlib.util.spec_from_file_location(rel.replace("/", "_")[:-3], os.path.join(ROOT, rel))
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def files():
    merged = {}
    for rel in WRITERS:
        for path, blocks in load(rel).files().items():
            if path in merged:
                raise SystemExit("write_generated_docs: two writers own %s" % path)
            merged[path] = blocks
    return merged


if __name__ == "__main__":
    raise SystemExit(generated_blocks.main(files(), sys.argv[1:], ROOT))
