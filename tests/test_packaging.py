"""The built wheel carries the grammars and templates and loads them from outside the repository."""

from __future__ import annotations

import os
import shutil
import site
import subprocess
import sys
import textwrap
import zipfile

import pytest

from tests.conftest import REPO

CHECK = textwrap.dedent("""
    import sys, importlib.resources
    import datcomkit
    from datcomkit.resources import grammar_text, template_environment
    assert datcomkit.__file__.startswith(sys.argv[1]), datcomkit.__file__
    assert "group: GROUP_START" in grammar_text("card.lark")
    assert importlib.resources.files("datcomkit.grammars").joinpath("card.lark").is_file()
    template = template_environment().get_template("card/card.dcm.j2")
    card = datcomkit.reads_card(" $SYNTHS XCG=1.0$\\nNEXT CASE\\n")
    text = datcomkit.write_card(card)
    assert text == " $SYNTHS XCG=1.0$\\nNEXT CASE\\n", text
    assert template.filename.startswith(sys.argv[1])
    print("OK", datcomkit.__version__)
""")


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    source = tmp_path_factory.mktemp("source")
    for name in ("pyproject.toml", "README.md", "datcomkit", "grammars", "templates"):
        path = REPO / name
        copy = shutil.copytree if path.is_dir() else shutil.copy
        copy(path, source / name)
    dist = tmp_path_factory.mktemp("dist")
    result = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "-q",
         "-w", str(dist), str(source)], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    (built,) = dist.glob("datcomkit-*.whl")
    return built


def test_wheel_contains_grammars_templates_and_package(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    assert "datcomkit/grammars/card.lark" in names
    assert "datcomkit/grammars/__init__.py" in names
    assert "datcomkit/templates/card/card.dcm.j2" in names
    modules = {path.relative_to(REPO).as_posix() for path in (REPO / "datcomkit").rglob("*.py")}
    assert modules - names == set(), "modules of the tree left out of the wheel (pyproject's packages list)"
    assert "datcomkit/py.typed" in names
    assert not any(name.startswith(("tests/", "samples/")) for name in names)


@pytest.fixture(scope="module")
def wheel_venv(wheel, tmp_path_factory):
    """A fresh venv with the wheel installed (its runtime dependencies from this test environment)."""
    venv = tmp_path_factory.mktemp("wheel") / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True, timeout=120)
    python = venv / "bin" / "python"
    result = subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "-q",
                             "--no-deps", "--no-index", str(wheel)], capture_output=True, text=True,
                            timeout=300)
    assert result.returncode == 0, result.stderr
    # The runtime dependencies come from this test environment, after the fresh venv's own
    # site-packages, so datcomkit itself is the one from the wheel.
    (venv_site,) = (venv / "lib").glob("python*/site-packages")
    (venv_site / "test-deps.pth").write_text("\n".join(site.getsitepackages()) + "\n")
    return venv


def test_wheel_installed_in_a_fresh_venv_loads_grammar_and_template(wheel_venv, tmp_path):
    venv, python = wheel_venv, wheel_venv / "bin" / "python"
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    result = subprocess.run([str(python), "-c", CHECK, str(venv)], cwd=elsewhere, capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("OK ")


def test_python_started_in_the_clone_reads_and_emits_with_the_wheel_installed(wheel_venv):
    # Started in the clone, Python imports the clone's datcomkit, which has no datcomkit.grammars
    # or datcomkit.templates packages (only the wheel maps them): the clone's folders are read.
    code = ("import datcomkit; m = datcomkit.compile('samples/freya.out', 'samples/freya.toml'); "
            "print(datcomkit.__file__, sorted(datcomkit.emit(m, 'c')))")
    result = subprocess.run([str(wheel_venv / "bin" / "python"), "-c", code], cwd=REPO, capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith(str(REPO / "datcomkit")) and "'freya_aero.c', 'freya_aero.h'" in result.stdout


def test_the_sources_pass_ruff():
    ruff = shutil.which("ruff", path=os.path.dirname(sys.executable)) or shutil.which("ruff")
    if ruff is None:
        pytest.skip("ruff is not installed (it comes with the test extra)")
    result = subprocess.run([ruff, "check", "--no-cache", "datcomkit", "tests", "bench"], cwd=REPO,
                            capture_output=True, text=True, timeout=120, check=False)
    assert result.returncode == 0, result.stdout
