"""`python -m fxc ...`: the `fxc` command (`fxc.cli.run`)."""
from .cli import run

if __name__ == "__main__":
    run()
