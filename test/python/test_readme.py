"""The Python examples of the README and of docs/ run as written."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def python_blocks():
    return [(page, block) for page in PAGES for block in re.findall(r"```python\n(.*?)```", page.read_text(), re.S)]


def test_the_docs_have_python_examples():
    assert any(page.name == "python_api.md" for page, _ in python_blocks())


def test_every_python_example_runs(capsys):
    for page, block in python_blocks():
        exec(compile(block, str(page), "exec"), {})
    out = capsys.readouterr().out
    assert "Status.OK" in out  # the ten lines end by printing the planner's status
