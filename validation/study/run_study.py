"""Runs the main study of Liu & Wu (Sec. 3) as a campaign of dense-channel
cases, then its analysis (study_analysis.py).

    run_study.py --preset reduced [--jobs 2]     # run what is not done yet, then analyse
    run_study.py --preset full --slurm job.sh    # write a Slurm job array instead
    run_study.py --preset full --case NAME       # one case (what each array task runs)
    run_study.py --preset reduced --analyse      # analysis only
    run_study.py --preset full --status          # what is done, running, interrupted, left
    run_study.py --preset full --order spread    # spread over Re_0 and phi first
    run_study.py --preset full --retry-failed    # run again the cases that failed before
    run_study.py --preset full --analyse --publish   # and copy the report and records into validation/study/

A preset (presets/NAME.toml) lists phi, Re_0, d, seeds and the LBM steps per
case. Every case runs examples/dense_channel/run_case.sh in its own folder
results/study/PRESET/CASE/; a finished case leaves done.json there and is
skipped on the next call, so an interrupted campaign resumes where it
stopped. The analysis writes each finished case's record (case_record.py)
to results/study/PRESET/records/; copied to validation/study/
report_PRESET/records/ with the report, it stands for the case on any
machine: the runner skips the case and the analysis reads its results from
it (delete the record to run the case again); an interrupted case continues from a restart pair (resume_point.py; LIGGGHTS
restart file and fluid checkpoint, written every preset `checkpoint_every`
LBM steps, default a twentieth of the case; run_case.sh removes them when
the case ends). A preset's `steady_window` W (LBM steps) and `steady_tol`
stop a case before lbm_steps once <|y_r|> has drifted by less than
steady_tol over the last complete window of W (in.dense_channel), and
done.json records the LBM step it stopped at. A case whose run fails by
itself (a watchdog stop, an input error) leaves failed.json with its first
ERROR line and is skipped by later calls until --retry-failed (from its
last checkpoint it would fail the same way); one stopped by a signal just
resumes. The wall time of a case
(done.json's wall_seconds) adds up all its runs: the runner keeps the
running sum in the case's wall_seconds.txt, so the time of an interrupted
run (up to the last second the runner saw it) counts when it resumes.
While cases run, a progress line per case (LBM step, P_f, wall time so far,
estimated time left from the rate of the current run, and where the steady
window under way ends) is printed every --every seconds.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOP = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
from case_record import records_dir  # noqa: E402
from case_state import (FAILED_FILE, case_dir, earlier_wall_seconds, first_error, has_failed,  # noqa: E402
                        is_done, print_status, progress_of, record_wall_seconds, resumes, steady_stop_of)
from study_preset import cases_of, load_preset, spread_order  # noqa: E402
RUN_CASE = os.path.join(TOP, "examples", "dense_channel", "run_case.sh")


def interrupted(returncode):
    """Whether a case's exit status means it was stopped from outside (a
    signal to the runner's child, or to lbdem under run_case.sh's bash:
    128 + SIGINT/SIGKILL/SIGTERM) rather than failed by itself."""
    return returncode < 0 or returncode in (128 + 2, 128 + 9, 128 + 15)


def cases_to_run(preset, cases, retry_failed=False):
    """(cases to run, cases skipped because they failed before). A case that
    failed by itself (a watchdog stop, an input error) fails the same way
    from its last checkpoint, so it is skipped until --retry-failed."""
    todo = [c for c in cases if not is_done(preset, c)]
    if retry_failed:
        return todo, []
    return [c for c in todo if not has_failed(preset, c)], [c for c in todo if has_failed(preset, c)]


class Run:
    """A running case: its process, when this run started, the wall time of
    the case's earlier (interrupted) runs, and the (LBM step, time) the rate
    of this run is measured from."""

    def __init__(self, proc, started, earlier, resumed):
        self.proc, self.started, self.earlier = proc, started, earlier
        # A fresh run starts at step 0; a resumed one at a checkpoint the
        # runner does not know: its first progress line sets the origin.
        self.origin = None if resumed else (0, started)

    def wall_seconds(self, now=None):
        return self.earlier + ((now or time.time()) - self.started)


def start_case(preset, case, launch=""):
    folder = case_dir(preset, case)
    os.makedirs(folder, exist_ok=True)
    for stale in ("done.json", FAILED_FILE):  # a rerun is neither done nor failed until it ends
        if os.path.exists(os.path.join(folder, stale)):
            os.remove(os.path.join(folder, stale))
    earlier, resumed = earlier_wall_seconds(folder), resumes(folder)
    env = dict(os.environ, LBDEM_COLLISION=case["collision"],
               LBDEM_CHECKPOINT=str(case["checkpoint_every"]),
               LBDEM_COUPLING=case["coupling"], LBDEM_FRAME=case["frame"], LBDEM_STEADY_WINDOW=str(case["steady_window"]), LBDEM_STEADY_TOL=str(case["steady_tol"]))
    if launch:
        env["LBDEM_LAUNCH"] = launch
    log = open(os.path.join(folder, "run_case.log"), "w")
    cmd = ["bash", RUN_CASE, folder, str(case["phi"]), str(case["d"]), str(case["re0"]),
           str(case["lbm_steps"]), str(case["seed"])]
    return Run(subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env), time.time(), earlier, resumed)


def finish_case(preset, case, status, run):
    folder = case_dir(preset, case)
    seconds = run.wall_seconds()
    record_wall_seconds(folder, seconds)
    record = dict(case, status=status, wall_seconds=seconds, resumed=run.earlier > 0.0,
                  steady_stop=steady_stop_of(folder))
    if status == 0:
        with open(os.path.join(folder, "done.json"), "w") as f:
            json.dump(record, f, indent=1)
    elif not interrupted(status):
        with open(os.path.join(folder, FAILED_FILE), "w") as f:
            json.dump(dict(record, error=first_error(folder)), f, indent=1)
    return record


def show_progress(preset, running):
    now = time.time()
    for case, run in running.items():
        p = progress_of(preset, case_by_name[case])
        if p is None:
            print(f"  {case:28s} starting", flush=True)
            continue
        step, _, pf = p
        total = case_by_name[case]["lbm_steps"]
        if run.origin is None:  # a resumed run's first progress line
            run.origin = (step, now)
        step0, t0 = run.origin
        rate = (step - step0) / (now - t0) if step > step0 and now > t0 else 0.0
        left = f"about {(total - step) / rate:7.0f} s left" if rate > 0 else "rate not measured yet"
        window = case_by_name[case].get("steady_window", 0)
        if window and step < total:  # where the steady stop is looked at next
            check = min((step // window + 1) * window, total)
            left += f"; next steady window ends at step {check}" + \
                (f" (about {(check - step) / rate:.0f} s)" if rate > 0 else "")
        print(f"  {case:28s} step {step:8d} / {total}  ({100.0 * step / total:5.1f} %)  P_f {pf:>6s}  "
              f"{run.wall_seconds(now):7.0f} s, {left}", flush=True)


def print_end(name, returncode, record):
    """The line a case's end leaves in the runner's output."""
    state = "done" if returncode == 0 else f"FAILED (exit {returncode}; see run_case.log)"
    print(f"{name}: {state} after {record['wall_seconds']:.0f} s", flush=True)


def supervise(preset, todo, jobs, every, launch=""):
    """Runs the cases of todo, `jobs` at a time, until all have ended: keeps
    each one's wall-time sum on disk while it runs (the sum survives a job
    killed at its time limit), prints a progress line every `every` seconds
    and a line at each start and end. Returns the names of the failed cases."""
    todo, running, failed = list(todo), {}, []
    last_report = time.time()
    while todo or running:
        while todo and len(running) < jobs:
            case = todo.pop(0)
            running[case["name"]] = start_case(preset, case, launch)
            print(f"started {case['name']}", flush=True)
        for name in list(running):
            run = running[name]
            if run.proc.poll() is None:
                record_wall_seconds(case_dir(preset, case_by_name[name]), run.wall_seconds())
                continue
            del running[name]
            record = finish_case(preset, case_by_name[name], run.proc.returncode, run)
            print_end(name, run.proc.returncode, record)
            if run.proc.returncode != 0:
                failed.append(name)
        if running and time.time() - last_report >= every:
            show_progress(preset, running)
            last_report = time.time()
        if running:
            time.sleep(min(1.0, every))
    return failed


def run_local(preset, cases, jobs, every, retry_failed=False):
    todo, skipped = cases_to_run(preset, cases, retry_failed)
    print(f"study '{preset['name']}': {len(cases)} cases, {len(cases) - len(todo) - len(skipped)} done, "
          f"{len(todo)} to run, {jobs} at a time", flush=True)
    if skipped:
        print(f"{len(skipped)} failed before and skipped (their {FAILED_FILE}; --retry-failed runs them again): "
              + " ".join(c["name"] for c in skipped), flush=True)
    return supervise(preset, todo, jobs, every)


def write_slurm(preset, cases, path, ranks):
    listing = os.path.splitext(path)[0] + ".cases"
    with open(listing, "w") as f:
        f.write("\n".join(c["name"] for c in cases) + "\n")
    with open(path, "w") as f:
        f.write(f"""#!/bin/bash
# Slurm job array for the '{preset['name']}' study: one MPI job of {ranks} ranks per case.
# Submit with: sbatch {os.path.basename(path)}   (then, when all are done:
#   {sys.executable} {os.path.abspath(__file__)} --preset {preset['name']} --analyse)
#SBATCH --job-name=lbdem-{preset['name']}
#SBATCH --array=0-{len(cases) - 1}
#SBATCH --ntasks={ranks}
#SBATCH --time=48:00:00
#SBATCH --output=lbdem-{preset['name']}-%a.out
set -euo pipefail
case=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" {os.path.abspath(listing)})
LBDEM_LAUNCH="srun" {sys.executable} {os.path.abspath(__file__)} --preset {preset['name']} --case "$case"
""")
    print(f"wrote {path} ({len(cases)} array tasks) and {listing}")


PUBLISHED = ("report.md", "cases.csv", "fit.json")
# Presets whose published reports validation/README.md and validation/study/README.md quote
# (validation/write_readme_tables.py and validation/study/write_readme_tables.py).
DOCUMENTED = ("full", "full_lab", "full_frame075", "reduced", "psm_lab", "psm_frame075")


def publish(preset):
    """Copies the analysis's report, CSV, fit, figures and records from
    results/study/PRESET/ to validation/study/report_PRESET/; a record there
    that the analysis no longer has (its case not in the preset) is left."""
    src = os.path.join(TOP, "results", "study", preset["name"])
    dst = os.path.dirname(records_dir(TOP, preset["name"]))
    os.makedirs(os.path.join(dst, "records"), exist_ok=True)
    files = [f for f in os.listdir(src) if f in PUBLISHED or (f.startswith("fig") and f.endswith(".png"))]
    records = sorted(os.listdir(os.path.join(src, "records")))
    for f in files:
        shutil.copy(os.path.join(src, f), dst)
    for f in records:
        shutil.copy(os.path.join(src, "records", f), os.path.join(dst, "records"))
    print(f"published {len(files)} report files and {len(records)} records to {dst}")
    if preset["name"] in DOCUMENTED:   # the READMEs' figures of these reports, written again from them
        subprocess.call([sys.executable, os.path.join(TOP, "scripts", "write_generated_docs.py")])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--preset", required=True, help="presets/NAME.toml, or a path to a .toml file")
    ap.add_argument("--jobs", type=int, default=2, help="cases run at the same time (one core each)")
    ap.add_argument("--every", type=float, default=60.0, help="seconds between progress reports")
    ap.add_argument("--case", help="run this one case now (e.g. inside a Slurm array task)")
    ap.add_argument("--slurm", metavar="SCRIPT", help="write a Slurm job array script and exit")
    ap.add_argument("--ranks", type=int, default=4, help="MPI ranks per case in the Slurm script")
    ap.add_argument("--analyse", action="store_true", help="only analyse the finished cases")
    ap.add_argument("--status", action="store_true",
                    help="print the state of every case (done, running, interrupted and where it resumes, "
                         "failed, to run) and exit")
    ap.add_argument("--retry-failed", action="store_true",
                    help="run again the cases that failed by themselves before (skipped otherwise)")
    ap.add_argument("--publish", action="store_true",
                    help="after the analysis, copy the report, its figures and the cases' records to "
                         "validation/study/report_PRESET/ (what goes into the repository)")
    ap.add_argument("--order", choices=("preset", "spread"), default="preset",
                    help="run cases in the preset's order, or spread over Re_0 and phi first (a "
                         "campaign stopped early still spans both)")
    a = ap.parse_args()

    preset = load_preset(a.preset)
    cases = cases_of(preset)
    global case_by_name
    case_by_name = {c["name"]: c for c in cases}
    if a.slurm:
        write_slurm(preset, cases, a.slurm, a.ranks)
        return 0
    if a.status:
        print_status(preset, cases)
        return 0
    if a.case:
        if a.case not in case_by_name:
            raise SystemExit(f"run_study.py: no case {a.case} in preset {preset['name']}")
        return 1 if supervise(preset, [case_by_name[a.case]], 1, a.every, os.environ.get("LBDEM_LAUNCH", "")) else 0
    order = spread_order(cases) if a.order == "spread" else cases
    failed = [] if a.analyse else run_local(preset, order, a.jobs, a.every, a.retry_failed)
    analysis = [sys.executable, os.path.join(HERE, "study_analysis.py"), "--preset", a.preset]
    status = subprocess.call(analysis)
    if a.publish and status == 0:
        publish(preset)
    if failed:
        print(f"{len(failed)} cases failed: {' '.join(failed)}")
    return 1 if failed or status else 0


case_by_name = {}

if __name__ == "__main__":
    sys.exit(main())
