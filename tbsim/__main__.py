"""Allow ``python -m tbsim``."""

from tbsim.cli import main

raise SystemExit(main())
