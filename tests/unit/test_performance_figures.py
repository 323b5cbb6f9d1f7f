"""docs/tools/performance_figures.py: the "Current figures" table of docs/performance.md,
regenerated from a bench results file (here a small fixture, not a bench run)."""

import importlib.util
import json
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCRIPT = REPO / "docs" / "tools" / "performance_figures.py"

# a partial results file in bench/run_bench.py's format: some figures, a list of runs, a
# string status, a boolean, the machine, and a key the script does not describe
FIXTURE = {
    "sim_300s_wall_s": 0.2345,
    "sim_300s_wall_runs_s": [0.241, 0.2251, 0.2345],
    "realtime_factor": 1279.3,
    "dt_s": 0.01,
    "n_strips": 54,
    "loads_eval_us": 2.512,
    "compile_cold_s": 135.4,
    "study_parallel_efficiency": 0.83,
    "study_workers_compiled": False,
    "sim_300s_regular_wave_wall_s": 3.29,
    "sim_300s_regular_wave_status": "ok",
    "study_failed_case_ids": [3, 17],
    "some_new_figure_us": 7.0,
    "machine": {"python": "3.11.9", "processor": "x86_64", "cpus": 2},
}

PAGE = """# Performance

Intro kept as it is.

<!-- figures:begin -->
old table
<!-- figures:end -->

## Design notes

Kept as well.
"""


@pytest.fixture(scope="module")
def tool():
    spec = importlib.util.spec_from_file_location("performance_figures", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture
def files(tmp_path):
    results = tmp_path / "results.json"
    results.write_text(json.dumps(FIXTURE))
    page = tmp_path / "performance.md"
    page.write_text(PAGE)
    return results, page


def _rows(text):
    """Table rows of the generated block, keyed by the figure's name."""
    rows = {}
    for line in text.splitlines():
        if line.startswith("| `"):
            cells = [c.strip() for c in line.strip("|").split(" | ")]
            rows[cells[0].strip("`")] = cells[1:]
    return rows


def test_table_written_between_the_markers(tool, files):
    results, page = files
    assert tool.main(["--results", str(results), "--doc", str(page)]) == 0
    text = page.read_text()
    assert "old table" not in text
    assert text.startswith("# Performance\n\nIntro kept as it is.\n\n<!-- figures:begin -->\n")
    assert text.endswith("<!-- figures:end -->\n\n## Design notes\n\nKept as well.\n")
    block = text[text.index(tool.BEGIN):text.index(tool.END)]
    assert "| figure | value | what it measures | goal |" in block
    assert "machine: python 3.11.9, processor x86_64, cpus 2" in block
    assert "time step 0.01 s" in block


def test_each_figure_with_its_unit_and_goal(tool, files):
    results, page = files
    tool.main(["--results", str(results), "--doc", str(page)])
    rows = _rows(page.read_text())
    value, what, goal = rows["sim_300s_wall_s"]
    assert value == "0.234 s (runs 0.225-0.241 s)"
    assert "300 s of the demo" in what
    assert goal == "≤ 0.3 s (issue 2): **met**"
    assert rows["realtime_factor"][0] == "1279"
    assert rows["realtime_factor"][2] == "≥ 1000 (issues 2 and 6): **met**"
    assert rows["loads_eval_us"][0] == "2.51 us (strips 54)"
    assert rows["loads_eval_us"][2] == ""  # no issue set a goal on it
    assert rows["compile_cold_s"][0] == "135 s"
    assert rows["compile_cold_s"][2] == "≤ 45 s (issue 18): **not met**"
    assert rows["study_parallel_efficiency"][2] == "≥ 0.8 (issue 7): **met**"
    assert rows["sim_300s_regular_wave_wall_s"][0] == "3.29 s (status ok)"
    # extras are shown in their figure's row, not as rows of their own
    assert "sim_300s_wall_runs_s" not in rows and "n_strips" not in rows


def test_missing_and_unknown_keys_are_named(tool, files):
    results, page = files
    tool.main(["--results", str(results), "--doc", str(page)])
    text = page.read_text()
    rows = _rows(text)
    assert "study_100_wall_s" not in rows
    missing = next(line for line in text.splitlines() if line.startswith("Not in this results"))
    assert "`study_100_wall_s`" in missing and "`cli_help_wall_s`" in missing
    assert "`sim_300s_wall_s`" not in missing
    assert "`some_new_figure_us` 7" in text
    assert "Failed study cases (ids): 3, 17." in text
    # a boolean extra without its main figure is not shown
    assert "workers compiled" not in text


def test_idempotent_and_check(tool, files):
    results, page = files
    assert tool.main(["--results", str(results), "--doc", str(page), "--check"]) == 1
    assert page.read_text() == PAGE  # --check writes nothing
    tool.main(["--results", str(results), "--doc", str(page)])
    first = page.read_text()
    tool.main(["--results", str(results), "--doc", str(page)])
    assert page.read_text() == first
    assert tool.main(["--results", str(results), "--doc", str(page), "--check"]) == 0


def test_note_on_the_conditions(tool, files):
    results, page = files
    tool.main(["--results", str(results), "--doc", str(page), "--note", "load average 4 "])
    assert "Conditions: load average 4\n\n| figure |" in page.read_text()
    tool.main(["--results", str(results), "--doc", str(page)])  # regenerated without: gone
    assert "Conditions:" not in page.read_text()


def test_bad_inputs_leave_the_page_alone(tool, files, tmp_path):
    results, page = files
    assert tool.main(["--results", str(tmp_path / "absent.json"), "--doc", str(page)]) == 2
    results.write_text("{not json")
    assert tool.main(["--results", str(results), "--doc", str(page)]) == 2
    assert page.read_text() == PAGE
    results.write_text(json.dumps(FIXTURE))
    page.write_text("# no markers\n")
    assert tool.main(["--results", str(results), "--doc", str(page)]) == 2
    assert page.read_text() == "# no markers\n"


def test_the_real_page_has_the_markers_once(tool):
    text = (REPO / "docs" / "performance.md").read_text()
    assert text.count(tool.BEGIN) == 1 and text.count(tool.END) == 1
    assert text.index(tool.BEGIN) < text.index(tool.END)
