"""Shared set-up of the Python module's tests: the natgrad program the references are compared
with (NATGRAD_CLI), the worked examples (docs/examples/python, importable), and Hypothesis
derandomised so that a run is reproducible (HYPOTHESIS_PROFILE=random draws afresh)."""
import json
import os
import pathlib
import shlex
import subprocess
import sys

from hypothesis import HealthCheck, settings

settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("random", deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "large_sample: a whole verdict at its default size, hundreds of thousands of "
        "episodes (label nightly in the sanitized build, whose fast tests run the same bindings "
        "on small samples)")

DOCS_EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "docs" / "examples"
PYTHON_EXAMPLES = DOCS_EXAMPLES / "python"
sys.path.insert(0, str(PYTHON_EXAMPLES))


def natgrad_cli():
    return os.environ["NATGRAD_CLI"]


def run_reference(command, case_file=None):
    """A case's printed reference command ("natgrad reference ... case.json") with --json, run
    on case_file: the finished process (stdout the JSON, stderr the message of a refusal)."""
    words = shlex.split(command.replace("case.json", str(case_file)))
    assert words[0] == "natgrad"
    return subprocess.run([natgrad_cli(), *words[1:], "--json"], capture_output=True, text=True)


def reference_json(command, case_file=None):
    result = run_reference(command, case_file)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)
