"""`python3 -m frep_farm`: the command line (frep_farm.cli)."""
import sys

from frep_farm.cli import main

sys.exit(main())
