"""The README's Python snippet runs as written (output redirected to tmp)."""
import os
import re

from conftest import ROOT


def test_readme_snippet(fmus, tmp_path, capsys):
    text = (ROOT / "README-python.md").read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    code = code.replace('"results/', f'"{tmp_path}/')
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        exec(compile(code, "README-python.md", "exec"), {})
    finally:
        os.chdir(cwd)
    assert (tmp_path / "case-b-tuned.csv").stat().st_size > 0
    assert "20.0" in capsys.readouterr().out
