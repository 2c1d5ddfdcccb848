"""The READMEs' Python snippets run as written (output redirected to tmp), and
what the user docs point to exists: the README's two commands (and CI calling
the test command), the repository paths the README names, and every relative
link (with its #anchor) of the user docs."""
import os
import re

import pytest

from conftest import ROOT

# Docs whose links are checked; the README's paths too.
USER_DOCS = ["README.md", "CHANGELOG.md", "README-python.md", "docs/benchmarks.md",
             "docs/model.md", "docs/tuning.md", "docs/realistic.md", "docs/comparison.md",
             "docs/controllers.md", "fmu/robustness/README.md",
             "fmu/fmi2-export/README.md", "fmu/cogiro_plant/README.md",
             "fmu/cogiro_controller/README.md", "master/README.md"]


@pytest.mark.parametrize("doc", ["README.md", "README-python.md"])
def test_readme_snippet(doc, fmus, tmp_path, capsys):
    text = (ROOT / doc).read_text()
    code = re.search(r"```python\n(.*?)```", text, re.S).group(1)
    code = code.replace('"results/', f'"{tmp_path}/')
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        exec(compile(code, doc, "exec"), {})
    finally:
        os.chdir(cwd)
    assert (tmp_path / "case-b-tuned.csv").stat().st_size > 0
    assert "20.0" in capsys.readouterr().out


def test_the_two_commands_exist_and_ci_runs_the_test_command():
    text = (ROOT / "README.md").read_text()
    for script in ("scripts/cogiro.sh", "scripts/test.sh"):
        assert f"\n{script} " in text, f"README no longer shows {script}"
        assert os.access(ROOT / script, os.X_OK), f"{script} is not an executable file"
    assert "scripts/test.sh" in (ROOT / ".ci" / "run").read_text()


def anchors(path):
    """GitHub's anchors of the headings of a Markdown file."""
    slugs = set()
    for line in path.read_text().splitlines():
        if line.startswith("#"):
            title = line.lstrip("#").strip().lower()
            slugs.add(re.sub(r"\s", "-", re.sub(r"[^\w\s-]", "", title)))
    return slugs


@pytest.mark.parametrize("doc", USER_DOCS)
def test_relative_links_point_to_existing_files_and_headings(doc):
    path = ROOT / doc
    if not path.exists():
        pytest.fail(f"{doc} is missing")
    broken = []
    for target, anchor in re.findall(r"\]\(([^)\s#]*)(#[^)\s]*)?\)", path.read_text()):
        if re.match(r"[a-z]+:", target):
            continue  # http(s), mailto
        dest = (path.parent / target).resolve() if target else path
        if not dest.exists():
            broken.append(f"{target}: no such file")
        elif anchor and dest.suffix == ".md" and anchor[1:] not in anchors(dest):
            broken.append(f"{target}{anchor}: no such heading")
    assert not broken, f"{doc}: " + "; ".join(broken)


def test_paths_the_readme_names_exist():
    text = (ROOT / "README.md").read_text()
    prefixes = r"(?:\.ci|scripts|presets|docs|fmu|master|src|tests|benches|modelDescription)/"
    missing = [p for p in re.findall(rf"`({prefixes}[^`\s]*)`", text)
               if not re.search(r"[<>*]", p) and not (ROOT / p).exists()]
    assert not missing, f"README.md names paths that do not exist: {missing}"
