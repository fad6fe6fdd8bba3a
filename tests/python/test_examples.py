"""examples/python/ runs as docs/PYTHON.md says."""
import os
import subprocess
import sys

import pytest

EXAMPLES = os.path.join(os.environ.get("PORCA_SOURCE_DIR", "."), "examples", "python")


def run(*args, cwd=None):
    r = subprocess.run([sys.executable, *args], capture_output=True, text=True, env=dict(os.environ), cwd=cwd)
    assert r.returncode == 0, r.stderr
    return r.stdout


@pytest.mark.skipif(os.environ.get("PORCA_SANITIZED") == "1",
                    reason="its bench drives POMDP-PORCA's exact trials, 4-5 minutes under ASan; the bindings it "
                           "uses are the ones test_python_planners runs under ASan (Release runs this)")
def test_the_vo_speed_example_benchmarks_and_plots(tmp_path):
    out = tmp_path / "vo"
    text = run(os.path.join(EXAMPLES, "vo_speed.py"), "--trials", "1", "--processes", "2", "--out", str(out))
    assert "plaza_150" in text and "vo-speed" in text and "pomdp-porca" in text
    assert (out / "summary.json").is_file()
    run(os.path.join(EXAMPLES, "plot_summary.py"), str(out))
    assert (out / "summary.png").stat().st_size > 1000


def test_the_step_loop_example_writes_a_replay(tmp_path):
    page = tmp_path / "loop.html"
    text = run(os.path.join(EXAMPLES, "step_loop.py"), "--porca", os.environ["PORCA_BIN"], "-o", str(page),
               cwd=os.environ.get("PORCA_SOURCE_DIR"))
    assert "reached goal" in text
    assert page.stat().st_size > 1000
