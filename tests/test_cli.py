"""``python -m masslib <command>``: the dispatcher and the warm-up command."""

import subprocess
import sys

from masslib import cli


def test_every_command_has_a_module_with_main():
    import importlib

    for name, (module, _) in cli.COMMANDS.items():
        assert callable(importlib.import_module(module).main), name


def test_unknown_command_is_exit_2_and_names_the_commands(capsys):
    assert cli.main(["nonsense"]) == 2
    err = capsys.readouterr().err
    assert "nonsense" in err and "broadside" in err and "warm" in err


def test_help_lists_the_commands(capsys):
    assert cli.main([]) == 0
    out = capsys.readouterr().out
    assert all(name in out for name in cli.COMMANDS)


def test_warm_compiles_the_kernels(capsys):
    assert cli.main(["warm", "--no-batch"]) == 0
    assert "kernels ready" in capsys.readouterr().out


def test_python_dash_m_masslib_dispatches():
    out = subprocess.run(
        [sys.executable, "-m", "masslib", "--help"], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0 and "workstation" in out.stdout
