# Smoke test of the example scripts of examples/python/: each runs on its tiny grid (--quick) and
# writes a PNG, so that a change of the module's interface cannot leave them broken.
import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR


@pytest.mark.parametrize("script", ["noise_sweep.py", "robots_sweep.py"])
def test_example_script_writes_a_png(script, tmp_path):
    out = tmp_path / (script[:-3] + ".png")
    p = subprocess.run([sys.executable, os.path.join(SOURCE_DIR, "examples", "python", script), "--quick", "--out", str(out)],
                       capture_output=True, text=True, timeout=120, env=os.environ)
    assert p.returncode == 0, p.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "exact" in p.stdout
