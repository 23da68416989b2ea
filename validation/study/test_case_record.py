"""A case's record (case_record.py): block averages of the snapshot field,
a record saved and loaded gives back the analysis's results, a summary-only
record read from the cases.csv the report writes gives back its numbers,
and the runner counts a case with a kept record as done."""
import os
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from study_check import check, exit_status  # noqa: E402
import case_record  # noqa: E402
import case_state  # noqa: E402
import study_preset  # noqa: E402
from study_report import write_report  # noqa: E402

# Block averages: u = column index on 10 x 12 cells, blocks of 4: the block
# means of the columns are 1.5, 5.5, 9.5; the last row of blocks has 2 rows.
ux = np.tile(np.arange(12.0), (10, 1))
coarse = case_record.coarse_field(ux, 4)
check("10 x 12 cells in blocks of 4: 3 x 3 blocks", coarse.shape == (3, 3))
check("block means of the columns 1.5, 5.5, 9.5", np.allclose(coarse, [[1.5, 5.5, 9.5]] * 3))
ramp = np.tile(np.arange(10.0)[:, None], (1, 12))
check("a partial block is averaged over its own cells (rows 8-9: 8.5)",
      np.allclose(case_record.coarse_field(ramp, 4)[:, 0], [1.5, 5.5, 8.5]))

preset = {"name": "unit", "lbm_steps": 1000, "seeds": [1], "phi": [0.1], "re0": [40], "d": [12]}
case = study_preset.cases_of(preset)[0]
result = dict(case, t=np.array([0, 500, 1000]), yr=np.array([0.3, 0.41, 0.42]), pf_t=np.array([0.0, 0.4, 0.45]),
              profile=np.linspace(0.0, 0.2, 20), pf=np.float64(0.4321), pf_err=np.float64(0.0123),
              yr_end=np.float64(0.4187), drift=np.float64(-0.0042), steady=np.bool_(True), particles=44,
              wall=321.6, wall_lower_bound=False, steps_run=1000, steady_stop=None, contacts=2, close_pairs=5,
              vx_mean=0.5512, vx_spread=0.1034, vx_max=0.8, pf_start=0.0, yr_start=0.3)
atoms = {"x": np.array([1e-3, 2e-3]), "y": np.array([1.5e-3, 2.5e-3]), "radius": np.array([2.4e-4, 2.4e-4])}
with tempfile.TemporaryDirectory() as folder:
    path = os.path.join(folder, "records", case["name"] + ".json")
    case_record.save_record(path, case_record.make_record(result, atoms, 1000, np.ones((100, 500)), 4e-5))
    back = case_record.load_record(path)
    check("a record is small (< 60 kB with a 100 x 500 field)", os.path.getsize(path) < 60000)
    check("the settings come back", all(back[k] == case[k] for k in case))
    check("the time series come back", all(np.array_equal(back[k], result[k]) for k in ("t", "yr", "pf_t", "profile")))
    check("the results come back", all(back[k] == result[k] for k in case_record.SCALARS))
    check("the snapshot keeps the disks", np.allclose(back["snapshot"]["x"], atoms["x"]) and back["snapshot"]["step"] == 1000)
    check("the field is kept in blocks of 4 cells (25 x 125, cell 1.6e-4 m)",
          np.shape(back["field"]["ux_over_umax"]) == (25, 125) and abs(back["field"]["cell"] - 1.6e-4) < 1e-12)
    check("a record from a run has time series", back["series"] is True)

    # Summary-only: the row the report writes, read back.
    write_report(preset, [back], [], {"status": "not fitted"}, folder)
    summary = case_record.from_cases_csv(os.path.join(folder, "cases.csv"), case, "a test")
    check("a cases.csv row gives a summary-only record", summary is not None and summary["series"] is False)
    for k, tol in (("pf", 1e-4), ("pf_err", 1e-4), ("yr_end", 1e-4), ("drift", 1e-4), ("vx_mean", 1e-4),
                   ("vx_spread", 1e-4), ("wall", 0.5)):
        check(f"{k} from the row: {summary[k]} (run: {float(result[k]):.4f})", abs(summary[k] - result[k]) <= tol)
    check("the start from the row", (summary["pf_start"], summary["yr_start"]) == (0.0, 0.3))
    check("counts and flags from the row", (summary["particles"], summary["steps_run"], summary["contacts"],
                                             summary["close_pairs"], summary["steady"]) == (44, 1000, 2, 5, True))
    check("a case the csv does not have: None",
          case_record.from_cases_csv(os.path.join(folder, "cases.csv"), dict(case, name="other"), "x") is None)

    # The start of a record without it: from the time series when they begin
    # at step 0, else from the packing (here a stand-in pack_case script
    # writing two disks, at y_r = -0.5 and 0.2).
    fake_pack = os.path.join(folder, "pack.sh")
    with open(fake_pack, "w") as f:
        f.write('printf "x\\n\\n2 atoms\\n\\nAtoms\\n\\n1 1 4e-4 40 1e-3 1e-3 0\\n'
                '2 1 4e-4 40 2e-3 2.4e-3 0\\n\\nVelocities\\n\\n1 0 0 0 0 0 0\\n" > "$1"\n')
    rec = case_record.make_record(dict(result, pf_start=None, yr_start=None))
    check("fill_start: from the series at step 0", case_record.fill_start(rec, fake_pack)
          and (rec["pf_start"], rec["yr_start"]) == (0.0, 0.3) and "start_source" not in rec)
    check("fill_start leaves a record that has its start", not case_record.fill_start(rec, fake_pack))
    bare = dict(summary, pf_start=None, yr_start=None)
    check("fill_start: a summary-only record from its packing (P_f 0.5, <|y_r|> 0.35)",
          case_record.fill_start(bare, fake_pack) and abs(bare["pf_start"] - 0.5) < 1e-12
          and abs(bare["yr_start"] - 0.35) < 1e-12 and "start_source" in bare)

    # The runner: a case with a kept record is done, without its run folder.
    case_state.TOP = folder
    check("no record, no run: not done", not case_state.is_done(preset, case))
    case_record.save_record(os.path.join(case_record.records_dir(folder, "unit"), case["name"] + ".json"), summary)
    check("a kept record: done", case_state.is_done(preset, case))

sys.exit(exit_status())
