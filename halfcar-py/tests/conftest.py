"""Shared helpers: the CLI itself (run inside the module, the same Rust library) is the oracle."""

import json

import halfcar
import pytest


def cli_json(*args):
    """`halfcar ARGS... --format json`, parsed; fails the test on a non-zero exit."""
    code, out, err = halfcar.cli([*args, "--format", "json"])
    assert code == 0, err
    return json.loads(out)


@pytest.fixture
def cli():
    return cli_json
