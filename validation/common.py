"""Shared pieces of the validation cases: running lbdem, recording checks.

Every case script calls run_lbdem() for its simulations and writes one
result.json through Result; report.py turns those into report.md. A run that
exits non-zero, stops early or leaves no output is a failed check, never a
skipped one.
"""
import json
import os
import subprocess
import sys
import time


def parse_args(argv=None):
    import argparse
    p = argparse.ArgumentParser()
    p.add_argument("--mode", choices=["quick", "full"], default="quick")
    p.add_argument("--lbdem", required=True, help="path of the lbdem executable")
    p.add_argument("--out", required=True, help="report folder")
    a = p.parse_args(argv)
    a.reuse = os.environ.get("VALIDATION_REUSE", "0") == "1"
    return a


class RunError(RuntimeError):
    pass


RUN_SECONDS = [0.0]   # wall time of this case's lbdem runs, as measured when they ran
RUN_COMMITS = set()   # the commits of the source the case's lbdem runs ran at (commit.txt per run)


def source_commit():
    """The commit of this checkout (LBDEM_COMMIT overrides it for an executable built elsewhere),
    marked when the solver's sources differ from it."""
    if os.environ.get("LBDEM_COMMIT"):
        return os.environ["LBDEM_COMMIT"]
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    try:
        commit = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True,
                                text=True).stdout.strip()
        changed = subprocess.run(["git", "status", "--porcelain", "--", "lbm_solver", "fix_lbm_coupling"],
                                 cwd=root, capture_output=True, text=True).stdout.strip()
    except OSError:
        return "not recorded"
    return (commit + " with local changes" if changed else commit) if commit else "not recorded"


def run_lbdem(lbdem, deck, workdir, variables, done_marker, reuse=False, timeout=None):
    """Runs `lbdem -in deck -var k v ...` in workdir (under nice, one at a time).

    Returns (log text, wall seconds). With reuse, a log that already holds
    done_marker is read instead of running again (analysis-only re-runs).
    Raises RunError when the run fails or does not reach done_marker.
    """
    os.makedirs(workdir, exist_ok=True)
    log_path = os.path.join(workdir, "log.txt")
    if reuse and os.path.exists(log_path):
        text = open(log_path, errors="replace").read()
        wall_path = os.path.join(workdir, "wall_seconds.txt")
        if done_marker in text:
            commit_path = os.path.join(workdir, "commit.txt")
            RUN_COMMITS.add(open(commit_path).read().strip() if os.path.exists(commit_path) else "not recorded")
            if os.path.exists(wall_path):
                wall = float(open(wall_path).read())
            else:                                 # older runs: LIGGGHTS' own loop times
                wall = sum(float(l.split()[3]) for l in text.splitlines()
                           if l.startswith("Loop time of")) or float("nan")
            RUN_SECONDS[0] += wall if wall == wall else 0.0
            return text, wall
    cmd = ["nice", "-n", "10", os.path.abspath(lbdem), "-in", os.path.abspath(deck),
           "-log", "none"]
    for k, v in variables.items():
        cmd += ["-var", str(k), str(v)]
    t0 = time.time()
    with open(log_path, "w") as log:
        log.write("# " + " ".join(cmd) + "\n")
        log.flush()
        try:
            proc = subprocess.run(cmd, cwd=workdir, stdout=log, stderr=subprocess.STDOUT,
                                  timeout=timeout)
            rc = proc.returncode
        except subprocess.TimeoutExpired:
            rc = "timeout"
    wall = time.time() - t0
    text = open(log_path, errors="replace").read()
    if rc != 0 or done_marker not in text:
        errors = [l for l in text.splitlines() if "ERROR" in l]
        raise RunError("lbdem %s (exit %s) in %s: %s" % (
            os.path.basename(deck), rc, workdir, errors[-1] if errors else "no completion line"))
    with open(os.path.join(workdir, "wall_seconds.txt"), "w") as f:
        f.write("%.2f\n" % wall)
    commit = source_commit()
    with open(os.path.join(workdir, "commit.txt"), "w") as f:
        f.write(commit + "\n")
    RUN_COMMITS.add(commit)
    RUN_SECONDS[0] += wall
    return text, wall


DECIDING = ("independent", "consistency")


def decides_pass(checks):
    """A case passes when it has checks that decide and all of those pass (the
    paper's own values are comparisons and regression bounds catch changes;
    neither is part of the verdict)."""
    deciding = [c for c in checks if c.get("kind", "independent") in DECIDING]
    return bool(deciding) and all(c["passed"] for c in deciding)


class Result:
    """Collects the checks of one case and writes result.json."""

    def __init__(self, case, title, out_dir):
        self.case, self.title, self.dir = case, title, out_dir
        self.checks, self.notes, self.figures, self.tables = [], [], [], []
        self.t0 = time.time()
        os.makedirs(out_dir, exist_ok=True)

    # What a check's reference is (report.md says it beside each check):
    #   independent  an analytic solution, a measurement, another method's
    #                published result: decides the case's verdict
    #   consistency  the code's own result by another route (e.g. the free
    #                disk against the lift's zero): decides it too, but is no
    #                validation
    #   paper        the reference paper's own values, shown beside the
    #                others as a comparison: reported, not part of the verdict
    #   comparison   an independent reference applied to the coupling that
    #                does not decide the case (the frame test: the bounce-back
    #                coupling beside the partially saturated cells): reported,
    #                not part of the verdict
    #   regression   a bound whose tolerance was set after a measurement (no
    #                error model gives it): it catches a change in the code's
    #                result and validates nothing; listed apart in the
    #                report, not part of the verdict
    # An independent or consistency check states its error model (where the
    # tolerance comes from) in its case script's docstring.
    KINDS = ("independent", "consistency", "paper", "comparison", "regression")

    def check(self, name, measured, reference, tolerance, passed, detail="", kind="independent", model=""):
        """model: where the tolerance comes from (the error model), shown beside it."""
        assert kind in self.KINDS, kind
        self.checks.append(dict(name=name, measured=measured, reference=reference,
                                tolerance=tolerance, passed=bool(passed), detail=detail, kind=kind,
                                model=model))
        word = ("within" if passed else "OUTSIDE") if kind == "regression" else \
            ("agrees" if passed else "differs") if kind in ("paper", "comparison") else ("PASS" if passed else "FAIL")
        print("  %-7s %s: %s (reference %s [%s], tolerance %s) %s" % (
            word, name, measured, reference, kind, tolerance, detail))
        sys.stdout.flush()

    def fail(self, name, why):
        self.check(name, "-", "-", "-", False, why)

    def note(self, text):
        self.notes.append(text)

    def figure(self, filename, caption):
        self.figures.append(dict(file=filename, caption=caption))

    def write(self):
        d = dict(case=self.case, title=self.title, checks=self.checks, notes=self.notes,
                 figures=self.figures, wall_seconds=time.time() - self.t0,
                 run_seconds=RUN_SECONDS[0], run_commits=sorted(RUN_COMMITS),
                 passed=decides_pass(self.checks))
        with open(os.path.join(self.dir, "result.json"), "w") as f:
            json.dump(d, f, indent=1)
        return d["passed"]


def fmt(x, digits=4):
    return "%.*g" % (digits, x)
