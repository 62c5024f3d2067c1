"""`python -m fxc ...`: the `fxc` command (`fxc.app.cli.run`)."""

from .app.cli import run

if __name__ == "__main__":
    run()
